// The module worker the lab model runs in (src/app/model-host/model-runner.ts does the work).
// An exception escapes to the main thread's onerror, where the host restarts the worker.

import type { FromWorker, ToWorker } from './protocol';
import { ModelRunner } from './model-runner';

const scope = self as unknown as { postMessage(m: FromWorker, t: Transferable[]): void; onmessage: ((e: MessageEvent<ToWorker>) => void) | null };
const runner = new ModelRunner((m, t) => scope.postMessage(m, t));
scope.onmessage = (e) => runner.handle(e.data);
