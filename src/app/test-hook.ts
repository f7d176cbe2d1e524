// window.meniscus: a read-only hook for tests and tools. Every getter returns a copy (plain
// JSON); nothing here can write into the model. The emulated XR device is exposed only with
// ?xr=emulate, so tests can drive its controllers. Beside it, window.meniscusAccess
// (src/app/access-hook.ts) for the accessibility tests and window.meniscusAutosave, the autosave's
// status (saves, failures, what was restored or set aside).
// Test-only: main.ts loads this module with import() only under ?ea, ?fuzz or an automated
// browser (navigator.webdriver, as the browser tests and the bench scripts drive it), and
// installs it before the first frame, so `meniscus.ready` still resolves after it is there. It
// is never part of the first-load bundle.

import { Vector3 } from 'three';
import { LAB_OFFSET } from '../lab/layout';
import type { LabReport } from '../lab/report';
import { Vec3 } from '../liquid/math/vec3';
import { grabPoint } from '../input/grabbables';
import { handleCentre } from '../input/xr-tools';
import type { LessonSession } from '../lesson/index';
import type { Access } from './access';
import { installAccessHook } from './access-hook';
import type { Lab } from './lab';
import type { LessonUI } from './lesson-ui';
import type { AutosaveStatus, LabAutosave } from './persist/lab-autosave';
import { clientPoint, worldPoint } from './object-points';
import { WorkerHost } from './model-host/worker-host';

export interface MeniscusHook {
  readonly ready: Promise<void>;
  report(): LabReport;
  stats(): ReturnType<Lab['stats']['summary']>;
  renderer(): string;
  /** the client-pixel point `dy` m up the object's axis (grab point helpers for tests) */
  clientPoint(id: string, dy?: number): { x: number; y: number } | null;
  worldPoint(id: string, dy?: number): { x: number; y: number; z: number } | null;
  /** client pixels of a model-space point (m, bench top y = 0) */
  clientOf(x: number, y: number, z: number): { x: number; y: number };
  /** the XR hands: handedness, grip position in the scene (m) and what each holds */
  xrHands(): { handedness: string; position: { x: number; y: number; z: number }; reach: { x: number; y: number; z: number }; held: string | null; turning: string | null }[];
  /** the glassware's tools: each stopcock's opening, drops and handle (scene m), each
   * pipette's filler mode, and what the XR tools did (turns by stick, trigger, twist; filler presses, inversions) */
  tools(): {
    stopcocks: Record<string, { open: number; drops: number; handle: { x: number; y: number; z: number } | null }>;
    pipettes: Record<string, { mode: string }>;
    xr: { stick: number; trigger: number; twist: number; filler: number; invert: number } | null;
  };
  /** the vortex in a container (MODEL.md §4): direction seen from above, ω (rad/s), a, dip */
  vortex(id: string): { direction: 'cw' | 'ccw' | null; omega: number; a_mm: number; dip_mm: number } | null;
  held(): string | null;
  particles(): number;
  /** the drawn stream (src/view/StreamMesh): flow per origin (mL/s; key −1 the tap and droppers), the
   * particles drawn, splashes started, mL left as wet patches, and up to `max` particles' model
   * positions with their client pixels and drawn radius (m) */
  stream(max?: number): {
    flows_mL_s: Record<string, number>;
    drawn: number;
    splashes: number;
    wet_mL: number;
    /** the stream's own JS per frame, ms (StreamMesh.sync, the last 600 frames) */
    js_ms_median: number;
    js_ms_p95: number;
    points: { x: number; y: number; z: number; cx: number; cy: number; r: number; origin: number }[];
  };
  xrPresenting(): boolean;
  /** the liquid outside the glass: per glass its film (mL, the strongest texel 0..1, the hanging drops drawn, the client pixels of its thickest cells, h in µm) and its inner film above the liquid (mL, strongest texel, drawn); the puddle's wet cells (model x, z, client pixels, wetness 0..1); the towel. `showFilms` false hides the films' sleeves (a pixel check's reference), true shows them again */
  wet(showFilms?: boolean): {
    films: Record<string, { film_mL: number; peak: number; drops: number; cells: { cx: number; cy: number; h_um: number }[]; inner: { film_mL: number; peak: number; drawn: boolean } | null }>;
    puddle: { mL: number; cells: { x: number; z: number; cx: number; cy: number; wet: number }[] };
    towel: { x: number; y: number; z: number; held_mL: number } | null;
  };
  /** the quality level in effect, whether it is chosen automatically, the last frame's draw calls and triangles, the shader programs made so far, the IBL and liquid refraction */
  quality(): { level: string; auto: boolean; draw_calls: number; triangles: number; programs: number; environment: boolean; refraction: boolean };
  /** VR presence: models loaded, rays shown, haptic pulses requested, turns and
   * recentrings, the bench height the learner sees (m above their floor), the viewer's scene
   * position, and every grabbable's grab point (scene m) */
  xrPresence(): {
    models: { controllers: number; hands: number };
    reticles: number;
    pulses: { grab: number; setDown: number; drop: number };
    turns: number;
    recentres: number;
    benchHeight_m: number;
    viewer: { x: number; y: number; z: number } | null;
    grabPoints: { id: string; x: number; y: number; z: number }[];
  };
  /** the lesson player's state (null: free exploration) */
  lesson(): unknown;
  /** the lab notebook's entries */
  notebook(): unknown[];
  /** what the VR lesson board shows and where its buttons are (scene m), or null */
  board(): unknown;
  /** the current UI language */
  language(): string;
  /** a script (?replay) is still driving the lab model */
  scripted(): boolean;
  /** where the model runs: 'worker', or 'main' (?worker=off, the fuzzers) */
  modelThread(): 'main' | 'worker';
  /** makes the model's worker throw, as a crashed one would (the lab restarts it) */
  crashModel(): void;
  /** how often the model's worker was restarted */
  modelRestarts(): number;
  readonly xrDevice?: unknown;
}

declare global {
  interface Window {
    meniscus?: MeniscusHook;
    meniscusAutosave?: { status(): AutosaveStatus & { enabled: boolean } };
  }
}

/** The parts the hooks read, as the composition root built them. */
export interface HookedApp {
  lab: Lab;
  access: Access;
  session: LessonSession | null;
  ui: LessonUI | null;
  xrDevice: unknown;
  /** the lab's autosave, null when saving is off */
  autosave: LabAutosave | null;
}

/** Installs window.meniscus, meniscusAccess and meniscusAutosave; `ready` resolves after the first frame. */
export function installHooks(app: HookedApp): void {
  installHook(app);
  installAccessHook(app.lab.view, app.access.viewPrefs, app.access.vrPrefs, app.access.captionBoard);
  const autosave = app.autosave;
  Object.defineProperty(window, 'meniscusAutosave', {
    value: Object.freeze({ status: () => ({ ...(autosave?.status ?? { saves: 0, failures: 0, lastError: null, loaded: null, setAside: null }), enabled: !!autosave }) }),
    writable: false,
    configurable: false,
  });
}

function installHook({ lab, access, session, ui, xrDevice }: HookedApp): void {
  const hook: MeniscusHook = {
    ready: lab.firstFrameDone,
    report: () => {
      // a test reads reports when it likes: from its first read on, the worker sends one with every frame
      if (lab.host instanceof WorkerHost) lab.host.reportEveryFrame();
      return lab.model.report();
    },
    stats: () => lab.stats.summary(),
    renderer: () => rendererName(lab),
    clientPoint: (id, dy = 0) => clientPoint(lab.grabbables, lab.view, String(id), Number(dy) || 0),
    worldPoint: (id, dy = 0) => worldPoint(lab.grabbables, String(id), Number(dy) || 0),
    clientOf: (x, y, z) => lab.view.toClient(Number(x), Number(y), Number(z)),
    xrHands: () =>
      lab.xr.hands.map((h) => {
        const p = h.space.getWorldPosition(new Vector3());
        const r = lab.xr.reachOf(h.index, new Vector3());
        return { handedness: h.handedness, position: { x: p.x, y: p.y, z: p.z }, reach: { x: r.x, y: r.y, z: r.z }, held: h.held?.id ?? null, turning: lab.xr.tools?.turningId(h.index) ?? null };
      }),
    tools: () => toolsState(lab),
    vortex: (id) => {
      const c = lab.model.report().containers[String(id)];
      return c ? { ...c.vortex } : null;
    },
    held: () => access.keyboard.held?.id ?? lab.heldId(),
    particles: () => lab.world.particles.count,
    stream: (max = 400) => streamState(lab, Math.max(0, Math.min(5000, Number(max) || 0))),
    xrPresenting: () => lab.view.renderer.xr.isPresenting,
    wet: (show) => wetState(lab, show),
    xrPresence: () => presence(lab),
    quality: () => {
      const v = lab.view;
      const r = v.renderer.info.render;
      return { level: v.quality, auto: v.qualityAuto, draw_calls: r.calls, triangles: r.triangles, programs: v.renderer.info.programs?.length ?? 0, environment: v.scene.environment !== null, refraction: v.backdrop.enabled };
    },
    lesson: () => (session?.player ? JSON.parse(JSON.stringify(session.player.state)) : null),
    notebook: () => JSON.parse(JSON.stringify(session?.notebook.entries ?? [])),
    board: () => ui?.boardState() ?? null,
    language: () => lab.i18n.language,
    scripted: () => lab.host.driving,
    modelThread: () => lab.host.thread,
    crashModel: () => {
      if (lab.host instanceof WorkerHost) lab.host.crash();
    },
    modelRestarts: () => (lab.host instanceof WorkerHost ? lab.host.restarts : 0),
    xrDevice: xrDevice ?? undefined,
  };
  Object.defineProperty(window, 'meniscus', { value: Object.freeze(hook), writable: false, configurable: false });
}

function presence(lab: Lab): ReturnType<MeniscusHook['xrPresence']> {
  const x = lab.xr;
  const xrm = lab.view.renderer.xr;
  let reticles = 0;
  lab.view.scene.traverse((o) => {
    if (o.name === 'xr-reticle' && o.visible) reticles++;
  });
  let viewer: { x: number; y: number; z: number } | null = null;
  if (xrm.isPresenting) {
    const p = lab.view.camera.getWorldPosition(new Vector3());
    viewer = { x: p.x, y: p.y, z: p.z };
  }
  const grabPoints = [];
  for (const g of lab.grabbables.all()) {
    const p = grabPoint(g, new Vec3());
    grabPoints.push({ id: g.id, x: p.x + LAB_OFFSET.x, y: p.y + LAB_OFFSET.y, z: p.z + LAB_OFFSET.z });
  }
  return {
    models: x.models.loaded(),
    reticles,
    pulses: { ...x.pulses },
    turns: x.comfort.turns,
    recentres: x.comfort.recentres,
    benchHeight_m: x.comfort.benchHeight,
    viewer,
    grabPoints,
  };
}

function toolsState(lab: Lab): ReturnType<MeniscusHook['tools']> {
  const stopcocks: ReturnType<MeniscusHook['tools']>['stopcocks'] = {};
  for (const [id, b] of lab.model.burettes) {
    const t = lab.stopcocks.find((s) => s.id === id);
    const h = t ? handleCentre(t.handle, new Vector3()) : null;
    stopcocks[id] = { open: b.open, drops: b.drops, handle: h ? { x: h.x, y: h.y, z: h.z } : null };
  }
  const pipettes: Record<string, { mode: string }> = {};
  for (const [id, p] of lab.model.pipettes) pipettes[id] = { mode: p.mode };
  return { stopcocks, pipettes, xr: lab.xr.tools ? { ...lab.xr.tools.counts } : null };
}

function wetState(lab: Lab, show: boolean | undefined): ReturnType<MeniscusHook['wet']> {
  const v = lab.view;
  const w = lab.world;
  const films: ReturnType<MeniscusHook['wet']>['films'] = {};
  const p = new Vec3();
  w.containers.forEach((c, ci) => {
    const f = w.wet.films[ci];
    const m = v.films.get(c.id);
    if (m && show !== undefined) {
      m.hidden = !show;
      m.sleeve.visible = show && f.totalVolume() > 0;
    }
    const order = Array.from(f.vol.keys()).sort((a, b) => f.vol[b] / f.area[b] - f.vol[a] / f.area[a]).slice(0, 24);
    const cells = order.filter((k) => f.vol[k] > 0).map((k) => {
      const j = Math.floor(k / f.na);
      const i = k % f.na;
      c.toWorld(p.set(f.rowR[j] * f.cos[i], f.rowY[j], f.rowR[j] * f.sin[i]), p);
      const q = v.toClient(p.x, p.y, p.z);
      return { cx: q.x, cy: q.y, h_um: (f.vol[k] / f.area[k]) * 1e6 };
    });
    const inner = w.wet.innerFilms[ci];
    const im = v.innerFilms.get(c.id);
    if (im && show !== undefined) {
      im.hidden = !show;
      im.sleeve.visible = show && (inner?.film.totalVolume() ?? 0) > 0;
    }
    films[c.id] = { film_mL: f.totalVolume() * 1e6, peak: m?.peak ?? 0, drops: m?.dropsDrawn ?? 0, cells, inner: inner && im ? { film_mL: inner.film.totalVolume() * 1e6, peak: im.peak, drawn: im.sleeve.visible } : null };
  });
  const pd = w.wet.puddle;
  const cells: ReturnType<MeniscusHook['wet']>['puddle']['cells'] = [];
  for (let c = 0; c < pd.vol.length && cells.length < 400; c++) {
    if (!(pd.vol[c] > 0)) continue;
    const x = pd.minX + ((c % pd.nx) + 0.5) * pd.cell;
    const z = pd.minZ + (Math.floor(c / pd.nx) + 0.5) * pd.cell;
    const q = v.toClient(x, 0, z);
    cells.push({ x, z, cx: q.x, cy: q.y, wet: Math.min(1, pd.vol[c] / (pd.hc * pd.cell * pd.cell)) });
  }
  const t = w.wet.towels[0];
  return { films, puddle: { mL: pd.totalVolume() * 1e6, cells }, towel: t ? { x: t.kin.position.x, y: t.kin.position.y, z: t.kin.position.z, held_mL: t.volume * 1e6 } : null };
}

function streamState(lab: Lab, max: number): ReturnType<MeniscusHook['stream']> {
  const v = lab.view;
  const f = v.particles.flow;
  const flows: Record<string, number> = {};
  for (let s = 0; s < f.slots; s++) if (f.q[s] > 0) flows[String(s - 1)] = f.q[s] * 1e6;
  const P = lab.world.particles;
  const rad = v.particles.mesh.geometry.getAttribute('aRad').array;
  const points = [];
  const step = Math.max(1, Math.ceil(P.count / Math.max(1, max)));
  for (let i = 0; i < P.count && points.length < max; i += step) {
    const c = v.toClient(P.px[i], P.py[i], P.pz[i]);
    points.push({ x: P.px[i], y: P.py[i], z: P.pz[i], cx: c.x, cy: c.y, r: rad[i], origin: P.origin[i] });
  }
  const t = v.particles.timing();
  return { flows_mL_s: flows, drawn: v.particles.drawn, splashes: v.splashes.started, wet_mL: (v.wet?.deposited ?? 0) * 1e6, js_ms_median: t.median, js_ms_p95: t.p95, points };
}

function rendererName(lab: Lab): string {
  const gl = lab.view.renderer.getContext();
  if (!gl) return 'none';
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  return String(ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}
