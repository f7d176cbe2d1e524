// ?fuzz and ?ea (after PhET's `?fuzz&ea`): wires the seeded fuzzers onto a running lab, scans
// its GPU buffers, and installs `window.meniscusDebug`, a frozen read-only hook for the fuzz and
// soak scripts: status(), log(), capture(), listeners(), gpu() (the first three are promises:
// the action recorder and the world's invariant checks run beside the model, on its worker,
// src/lab/checked-recording.ts).
// A broken invariant is reported once with console.error, naming the seed; the full action log
// is in meniscusDebug.log() (scripts/fuzz.mjs writes it to artifacts/) and replays headless:
// `npx meniscus replay LOG.json`.

import type { WebGLRenderer } from 'three';
import type { Object3D } from 'three';
import type { ActionLogData } from '../../lab/action-log';
import type { LabModel } from '../../lab/lab-model';
import type { ModelHost } from '../model-host/model-host';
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

/** how often the GPU buffers are scanned under ?ea, ms */
const GPU_EVERY_MS = 150;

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
      status(): Promise<DebugStatus>;
      log(): Promise<ActionLogData>;
      capture(): Promise<{ status: DebugStatus; log: ActionLogData; report: unknown }>;
      listeners(): ReturnType<typeof listenerCount>;
      gpu(): { geometries: number; textures: number; programs: number };
      stopFuzz(): void;
    };
  }
}

export function installHardening(lab: HardenedLab, host: Pick<ModelHost, 'debug' | 'onFailure' | 'model'>, o: HardeningOptions): void {
  const mode: ActionLogData['mode'] = !o.fuzz ? 'manual' : o.xrDevice ? 'xr' : 'desktop';
  let gpuChecks = 0;
  let gpuFailure: ActionLogData['failure'] | null = null;
  let fuzzer: { tick(): void; stop(): void; events: number } | null = null;
  let timer: ReturnType<typeof setInterval> | undefined;
  const stopFuzz = () => {
    clearInterval(timer);
    fuzzer?.stop();
  };
  let failed = false;
  const fail = (f: NonNullable<ActionLogData['failure']>, log: ActionLogData | null) => {
    if (failed) return;
    failed = true;
    stopFuzz();
    const json = log ? JSON.stringify(log) : '';
    console.error(
      `[ea] invariant "${f.invariant}" broken at frame ${f.frame}: ${f.message}. seed=${o.seed} ` +
        `(reproduce: open with ?fuzz&ea&seed=${o.seed}, or replay the action log headless: npx meniscus replay LOG.json). ` +
        (log && json.length < 200_000 ? `action log: ${json}` : `action log: ${json.length} bytes, read it with meniscusDebug.log()`),
    );
  };
  // the model's invariants are checked where it steps (its worker, or this thread): a failure is told here
  host.onFailure((f, log) => fail(f, log));
  // the GPU buffers are the page's: scanned here, a few times a second
  if (o.ea) {
    const gpu = setInterval(() => {
      if (failed) return clearInterval(gpu);
      gpuChecks++;
      const g = checkGpuBuffers(lab.view.scene);
      if (!g.bad) return;
      gpuFailure = { frame: host.model.steps, invariant: 'gpu', message: `non-finite value in a GPU buffer: ${g.bad}` };
      fail(gpuFailure, null);
    }, GPU_EVERY_MS);
  }
  const status = async (): Promise<DebugStatus> => {
    const d = await host.debug(false);
    return { seed: o.seed, fuzz: o.fuzz, ea: o.ea, mode, frames: d.status.frames, events: fuzzer?.events ?? 0, checks: d.status.checks, gpuChecks, failure: d.status.failure ?? gpuFailure };
  };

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
    status,
    log: async () => (await host.debug(true)).log!,
    /** the status, the log and the report, all of one step (the lab keeps stepping between two reads) */
    capture: async () => {
      const d = await host.debug(true);
      return { status: { seed: o.seed, fuzz: o.fuzz, ea: o.ea, mode, frames: d.status.frames, events: fuzzer?.events ?? 0, checks: d.status.checks, gpuChecks, failure: d.status.failure ?? gpuFailure }, log: d.log!, report: d.report };
    },
    listeners: () => listenerCount(),
    gpu: () => {
      const m = lab.view.renderer.info;
      return { geometries: m.memory.geometries, textures: m.memory.textures, programs: m.programs?.length ?? 0 };
    },
    stopFuzz,
  };
  Object.defineProperty(window, 'meniscusDebug', { value: Object.freeze(hook), writable: false, configurable: false });
}
