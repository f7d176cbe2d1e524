// `npm run bench [-- --json] [-- --only NAME] [-- --same-process]`: times every benchmark case per
// 90 Hz frame of simulated time and reports median and p95 ms. Targets are reported, never asserted.
// An allocation probe measures the heap across the step loop of a case (after GC).
// Each case runs in a process of its own (as a lab page runs one bench): run one after another in
// one process, the earlier cases' shapes leave the JIT's inline caches polymorphic and slow the
// later ones (lab-default measured 0.95 ms after the liquid and colour cases, 0.60 ms alone).
// --same-process runs them all in this one, as before.
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { BenchCase } from './case';
import { liquidCases } from './liquid';

async function optional(file: string, name: string): Promise<BenchCase[]> {
  const path = fileURLToPath(new URL(file, import.meta.url));
  if (!existsSync(path)) return [];
  const mod = (await import(path)) as Record<string, BenchCase[]>;
  return mod[name] ?? [];
}

interface Result {
  case: string;
  median_ms: number;
  p95_ms: number;
  frames: number;
  heap_growth_kB?: number;
}

function quantile(sorted: number[], q: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor(q * (sorted.length - 1) + 0.5))];
}

function run(c: BenchCase): Result {
  const frame = c.setup();
  const warm = Math.min(60, Math.ceil(c.frames / 5));
  for (let i = 0; i < warm; i++) frame();
  const times: number[] = new Array(c.frames);
  const gc = (globalThis as { gc?: () => void }).gc;
  gc?.();
  const heap0 = process.memoryUsage().heapUsed;
  for (let i = 0; i < c.frames; i++) {
    const t0 = performance.now();
    frame();
    times[i] = performance.now() - t0;
  }
  gc?.();
  const heap1 = process.memoryUsage().heapUsed;
  times.sort((a, b) => a - b);
  const r: Result = { case: c.name, median_ms: quantile(times, 0.5), p95_ms: quantile(times, 0.95), frames: c.frames };
  if (gc) r.heap_growth_kB = Math.round((heap1 - heap0 - times.length * 8) / 1024);
  return r;
}

/** One case in a fresh Node process (this script with --only), its result read from its JSON. */
function runAlone(name: string): Result {
  const out = execFileSync(process.execPath, [...process.execArgv, fileURLToPath(import.meta.url), '--only', name, '--json'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  const found = (JSON.parse(out) as Result[]).find((r) => r.case === name);
  if (!found) throw new Error(`bench: the case ${name} reported nothing`);
  return found;
}

const args = process.argv.slice(2);
const json = args.includes('--json');
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : null;
const cases = [...liquidCases, ...(await optional('./colour.ts', 'colourCases')), ...(await optional('./lab.ts', 'labCases')), ...(await optional('./chem.ts', 'chemCases')), ...(await optional('./solids.ts', 'solidsCases')), ...(await optional('./films.ts', 'filmCases'))];
const results: Result[] = [];
const isolate = !only && !args.includes('--same-process');
for (const c of cases) {
  if (only && c.name !== only) continue;
  const r = isolate ? runAlone(c.name) : run(c);
  results.push(r);
  if (!json) console.log(`${r.case.padEnd(18)} median ${r.median_ms.toFixed(3).padStart(8)} ms   p95 ${r.p95_ms.toFixed(3).padStart(8)} ms   (${r.frames} frames${r.heap_growth_kB !== undefined ? `, heap ${r.heap_growth_kB} kB` : ''})`);
}
// The allocation probe: the heap before and after 10⁴ world steps of a pour (after GC).
if (!only || only === 'alloc-probe') {
  const gc = (globalThis as { gc?: () => void }).gc;
  const step = liquidCases[0].setup();
  for (let i = 0; i < 500; i++) step();
  gc?.();
  const h0 = process.memoryUsage().heapUsed;
  // each frame is 1/90 s ≈ 1.33 steps of 1/120 s: 7500 frames ≈ 10⁴ steps
  for (let i = 0; i < 7500; i++) step();
  gc?.();
  const grown = Math.round((process.memoryUsage().heapUsed - h0) / 1024);
  const r = { case: 'alloc-probe-10k-steps', median_ms: 0, p95_ms: 0, frames: 7500, heap_growth_kB: grown };
  results.push(r);
  if (!json) console.log(`alloc-probe        heap growth over 10⁴ steps of a pour: ${grown} kB${gc ? '' : ' (run with --expose-gc for a clean figure)'}`);
}
if (json) console.log(JSON.stringify(results, null, 2));
else console.log('targets (reported, not asserted): pour-200mL ≤ 0.3 ms; ice-4-cubes ≤ 0.3 ms; dribble-pour, puddle-spread ≤ 0.3 ms; lab-default ≤ 0.6 ms; lab-rest ≤ 0.05 ms; cost linear in cells and particles; idle nearly free; no heap growth in the step loop');
