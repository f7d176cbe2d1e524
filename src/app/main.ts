// Entry point: parse and validate the URL, install the emulated headset when asked
// (?xr=emulate, before the VR button is made), boot the LMS layer when an LMS launched the page
// (cmi5 parameters or ?lms=scorm12: a dynamic import, so the plain lab never loads it), pick the
// learner's seed (the LMS's learner, ?seed=, or this browser's id), build the lab with the
// learner's progress (src/app/lab-app.ts, the composition root), and start the loop. The test
// tools are imported only when asked: the read-only hooks (src/app/test-hook.ts) under ?ea, ?fuzz
// or an automated browser (navigator.webdriver: the browser tests and bench scripts), the
// fuzzers and invariant checks (src/app/fuzz) under ?fuzz or ?ea; so none of them is in the
// first-load bundle. No inline scripts, no eval: runs under a strict CSP.

import './style.css';
import { vrButton } from '../input/vr-button';
import { browserStore } from '../storage/kv';
import { watchContextLoss } from './faults/context-loss';
import { Notices } from './faults/notice';
import { createLabApp, keepProgress, pageI18n } from './lab-app';
import { browserLearnerId } from './learner';
import { parseLearnerParams } from './learner-params';
import type { LmsLink } from './lms-link';
import { parseParams } from './params';
import { installPersistence } from './persist/index';
import { clientPoint, worldPoint } from './object-points';

async function boot(): Promise<void> {
  const params = parseParams(location.search);
  const learner = parseLearnerParams(location.search);
  // outside the fuzzer ?seed= is the learner's (checked by parseLearnerParams), not the fuzzer's number
  for (const w of params.warnings) if (params.fuzz || !w.startsWith('?seed:')) console.warn(`ignored URL parameter ${w}`);
  for (const w of learner.warnings) console.warn(`ignored URL parameter ${w}`);
  // started now, so the download overlaps the build; awaited before the first frame
  const testHook = params.ea || params.fuzz || navigator.webdriver === true ? import('./test-hook') : null;
  if (params.ea) (await import('./fuzz/listener-count')).installListenerCount();
  let xrDevice: unknown = null;
  if (params.xrEmulate) {
    const { XRDevice, metaQuest3 } = await import('iwer');
    const device = new XRDevice(metaQuest3);
    device.installRuntime({ forceInstall: true });
    xrDevice = device;
  }
  const kv = browserStore();
  type Slot = 'lms' | 'lms-moveon' | 'lms-rejected';
  const pending: [Slot, string | null, Record<string, string | number> | undefined][] = [];
  let notify = (slot: Slot, key: string | null, values?: Record<string, string | number>): void => {
    pending.push([slot, key, values]);
  };
  let link: LmsLink | null = null;
  let lmsError: string | null = null;
  if (learner.lms) {
    try {
      const { startLms } = await import('./lms/index');
      link = await startLms(learner.lms, location.href, { kv, notify: (slot, k, v) => notify(slot, k, v) });
    } catch (e) {
      lmsError = e instanceof Error ? e.message : String(e);
      console.warn(`lms: not connected: ${lmsError}`);
    }
  }
  const save = !params.noAutosave && !params.fuzz;
  const seed = link?.seed ?? learner.seed ?? (await browserLearnerId(kv));
  const root = document.getElementById('app')!;
  let restarted = (): void => undefined;
  const { lab, access, session, ui, replaying, scoped, progress } = await createLabApp(root, {
    particles: params.particles,
    search: location.search,
    seed,
    showSeed: !link,
    link,
    kv,
    save,
    // the fuzzers' run is recorded and, under ?ea, checked every frame, beside the model
    record: params.fuzz || params.ea ? { seed: params.fuzz ? params.seed : null, mode: !params.fuzz ? 'manual' : xrDevice ? 'xr' : 'desktop', keep: params.fuzz, ea: params.ea } : null,
    onModelRestart: () => restarted(),
  });
  lab.frameClock_Hz = params.frameClock;
  if (params.fuzz || params.ea) {
    const { installHardening } = await import('./fuzz/index');
    const hardened = {
      model: lab.model,
      view: lab.view,
      grabbables: lab.grabbables,
      hud: lab.hud,
      clientPoint: (id: string, dy?: number) => clientPoint(lab.grabbables, lab.view, id, dy),
      worldPoint: (id: string, dy?: number) => worldPoint(lab.grabbables, id, dy),
    };
    installHardening(hardened, lab.host, { ...params, xrDevice });
  }
  const notices = new Notices(root);
  notify = (slot, key, values) => {
    notices.set(slot, key ? lab.i18n.t(key, values) : null);
  };
  for (const [s, k, v] of pending.splice(0)) notify(s, k, v);
  restarted = () => notices.set('model', lab.i18n.t('faults.modelRestarted'));
  if (lmsError) notices.set('lms', lab.i18n.t('lms.launchError', { message: lmsError }));
  else if (link?.readOnly) notices.set('lms-mode', lab.i18n.t('lms.readOnly'));
  if (progress?.restored) notices.set('progress', lab.i18n.t('lesson.restored'));
  if (progress?.problem) notices.set('progress', lab.i18n.t(progress.problem));
  watchContextLoss(lab.view.renderer, lab.view.scene, notices, { lost: () => lab.i18n.t('faults.contextLost') });
  // a scripted replay starts from the lesson's own bench, never from a save (it still saves)
  const lessonId = session.lesson?.id;
  const persisted = installPersistence(lab, { notices, enabled: save, restore: !replaying, ...(lessonId ? { store: scoped, key: `lab:${lessonId}` } : {}) });
  let stopProgress = progress && save ? keepProgress(scoped, progress, () => notices.set('progress', lab.i18n.t('lms.storageFull'))) : null;
  ui.onRestart = () => link?.restarted(session.player!);
  await link?.connect(session.player);
  addEventListener('pagehide', (e) => {
    stopProgress?.(); // writes what is pending
    stopProgress = e.persisted && progress && save ? keepProgress(scoped, progress, () => {}) : null;
    link?.leave();
  });
  if (link) {
    const exit = lab.hud.addButton('hud.button.exit', 'exit', () => {
      exit.disabled = true;
      void link.exit().then((to) => {
        if (to) location.assign(to);
        else notices.set('lms', lab.i18n.t('lms.exited'));
      });
    });
  }
  // the particle-rendering bench: the tap runs at ?stress particles/s into the sink
  if (params.stress > 0) lab.model.setTap(true, params.stress * lab.world.particleVolume);
  lab.hud.toolbar.appendChild(vrButton(lab.view.renderer, () => undefined, lab.i18n));
  if (params.perf) lab.hud.toggleFrameTime();
  const autosave = await persisted; // the saved lab is back before the first frame
  // the hooks are in place before the first frame, so a test that awaits meniscus.ready finds them all
  if (testHook) (await testHook).installHooks({ lab, access, session, ui, xrDevice, autosave });
  lab.start();
}

boot().catch((err) => {
  console.error('Meniscus failed to start', err);
  const msg = document.createElement('p');
  msg.className = 'fatal';
  msg.textContent = pageI18n(location.search).t('app.startFailed', { message: err instanceof Error ? err.message : String(err) });
  document.body.appendChild(msg);
});
