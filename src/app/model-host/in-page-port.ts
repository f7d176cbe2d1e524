// The model's runner in the page's own thread behind the same messages as its worker: where a
// module worker cannot start (a CSP without worker-src, a browser without module workers), and
// in the unit tests. Each message is structured-cloned and delivered on a later task, as
// postMessage does, so the host cannot tell the difference.

import { ModelRunner } from './model-runner';
import type { FromWorker, ToWorker } from './protocol';
import type { WorkerPort } from './worker-host';

export class InPagePort implements WorkerPort {
  onmessage: ((e: { data: FromWorker }) => void) | null = null;
  onerror: ((e: { message?: string }) => void) | null = null;
  /** terminated: nothing more is delivered either way */
  dead = false;
  private readonly runner = new ModelRunner((m) => {
    const c = structuredClone(m);
    setTimeout(() => {
      if (!this.dead) this.onmessage?.({ data: c });
    }, 0);
  });

  postMessage(m: ToWorker): void {
    const c = structuredClone(m);
    setTimeout(() => {
      if (this.dead) return;
      try {
        this.runner.handle(c);
      } catch (e) {
        this.onerror?.({ message: e instanceof Error ? e.message : String(e) });
      }
    }, 0);
  }

  terminate(): void {
    this.dead = true;
  }
}
