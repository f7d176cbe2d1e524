// ?fuzz and ?ea (after PhET's `?fuzz&ea`): wires the action recorder, the invariant
// checks and the seeded fuzzers onto a running lab, and installs `window.meniscusDebug`, a
// frozen read-only hook for the fuzz and soak scripts: status(), log(), listeners(), gpu().
// A broken invariant is reported once with console.error, naming the seed; the full action log
// is in meniscusDebug.log() (scripts/fuzz.mjs writes it to artifacts/) and replays headless:
// `npx meniscus replay LOG.json`.

import type { WebGLRenderer } from 'three';
import type { Object3D } from 'three';
import { type ActionLogData, ActionRecorder } from '../../lab/action-log';
import { checkWorld } from '../../lab/assertions';
import type { LabModel } from '../../lab/lab-model';
import { DesktopFuzzer } from './desktop-fuzzer';
import { checkGpuBuffers } from './gpu-buffers';
import { listenerCount } from './listener-count';
import { type EmulatedDevice, XRFuzzer } from './xr-fuzzer';

/** The parts of the Lab the hardening tools use. */
export interface HardenedLab {
  readonly model: LabModel;
  readonly view: { readonly scene: Object3D; readonly renderer: WebGLRenderer; readonly domElement: HTMLCanvasElement };
  readonly grabbables: { all(): IterableIterator<{ id: string }> };
  readonly hud: { readonly toolbar: HTMLElement };
  clientPoint(id: string, dy?: number): { x: number; y: number } | null;
  worldPoint(id: string, dy?: number): { x: number; y: number; z: number } | null;
}

export interface HardeningOptions {
  fuzz: boolean;
  ea: boolean;
  seed: number;
  fuzzRate: number;
  xrDevice: unknown;
}

/** GPU buffers are scanned every this many frames under ?ea */
const GPU_EVERY = 10;

export interface DebugStatus {
  seed: number;
  fuzz: boolean;
  ea: boolean;
  mode: ActionLogData['mode'];
  frames: number;
  events: number;
  checks: number;
  gpuChecks: number;
  failure: ActionLogData['failure'] | null;
}

declare global {
  interface Window {
    meniscusDebug?: {
      status(): DebugStatus;
      log(): ActionLogData;
      listeners(): ReturnType<typeof listenerCount>;
      gpu(): { geometries: number; textures: number; programs: number };
      stopFuzz(): void;
    };
  }
}

export function installHardening(lab: HardenedLab, o: HardeningOptions): void {
  const mode: ActionLogData['mode'] = !o.fuzz ? 'manual' : o.xrDevice ? 'xr' : 'desktop';
  let checks = 0;
  let gpuChecks = 0;
  let fuzzer: { tick(): void; stop(): void; events: number } | null = null;
  let timer: ReturnType<typeof setInterval> | undefined;
  const stopFuzz = () => {
    clearInterval(timer);
    fuzzer?.stop();
  };
  const fail = (frame: number, invariant: string, message: string) => {
    if (rec.failure) return;
    rec.failure = { frame, invariant, message };
    stopFuzz();
    const log = JSON.stringify(rec.data());
    console.error(
      `[ea] invariant "${invariant}" broken at frame ${frame} (t = ${lab.model.time.toFixed(3)} s): ${message}. seed=${o.seed} ` +
        `(reproduce: open with ?fuzz&ea&seed=${o.seed}, or replay the action log headless: npx meniscus replay LOG.json). ` +
        (log.length < 200_000 ? `action log: ${log}` : `action log: ${log.length} bytes, read it with meniscusDebug.log()`),
    );
  };
  const rec = new ActionRecorder(lab.model, o.fuzz ? o.seed : null, mode, (frame) => {
    if (!o.ea || rec.failure) return;
    checks++;
    const v = checkWorld(lab.model.world);
    if (v) return fail(frame, v.invariant, v.message);
    if (checks % GPU_EVERY === 1) {
      gpuChecks++;
      const g = checkGpuBuffers(lab.view.scene);
      if (g.bad) fail(frame, 'gpu', `non-finite value in a GPU buffer: ${g.bad}`);
    }
  }, o.fuzz);

  if (o.fuzz) {
    const ids = [...lab.grabbables.all()].map((g) => g.id);
    const period = 1000 / o.fuzzRate;
    const start = () => {
      if (timer === undefined) timer = setInterval(() => fuzzer?.tick(), period);
    };
    if (o.xrDevice) {
      const xr = new XRFuzzer(o.xrDevice as EmulatedDevice, { ids, worldPoint: (id, dy) => lab.worldPoint(id, dy) }, o.seed);
      fuzzer = xr;
      lab.view.renderer.xr.addEventListener('sessionstart', start);
      // press Enter VR once it is enabled (IWER needs no user gesture; a real headset would)
      const press = setInterval(() => {
        const b = document.getElementById('enter-vr') as HTMLButtonElement | null;
        if (!b || b.disabled) return;
        clearInterval(press);
        b.click();
      }, 200);
    } else {
      fuzzer = new DesktopFuzzer(
        {
          canvas: lab.view.domElement,
          ids,
          clientPoint: (id, dy) => lab.clientPoint(id, dy),
          buttons: () => [...lab.hud.toolbar.querySelectorAll<HTMLElement>('button:not(#enter-vr)')],
        },
        o.seed,
      );
      start();
    }
  }

  const hook = {
    status: (): DebugStatus => ({ seed: o.seed, fuzz: o.fuzz, ea: o.ea, mode, frames: rec.frameCount, events: fuzzer?.events ?? 0, checks, gpuChecks, failure: rec.failure ?? null }),
    log: () => rec.data(),
    listeners: () => listenerCount(),
    gpu: () => {
      const m = lab.view.renderer.info;
      return { geometries: m.memory.geometries, textures: m.memory.textures, programs: m.programs?.length ?? 0 };
    },
    stopFuzz,
  };
  Object.defineProperty(window, 'meniscusDebug', { value: Object.freeze(hook), writable: false, configurable: false });
}
