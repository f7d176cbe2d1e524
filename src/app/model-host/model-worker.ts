// The module worker the lab model runs in (src/app/model-host/model-runner.ts does the work).
// An exception escapes to the main thread's onerror, where the host restarts the worker; a
// worker that just stops (the tests' 'crash': as a browser ends one under memory pressure) is
// noticed by the host's watchdog.

import type { FromWorker, ToWorker } from './protocol';
import { ModelRunner } from './model-runner';

const scope = self as unknown as { postMessage(m: FromWorker, t: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null; close(): void };
const runner = new ModelRunner((m, t) => scope.postMessage(m, t));
scope.onmessage = (e) => {
  if (e.data.type === 'crash') scope.close();
  else runner.handle(e.data);
};
