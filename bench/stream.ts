// The stream's own JS per frame (src/view/StreamMesh.sync: flow estimate, capsules, colours,
// landing prediction) with 5000 particles in flight, in Node's V8 (the same engine as Chromium;
// no WebGL is needed to fill the buffers). Two pours and a tap, 12 tracer channels. Reports
// the median and p95 over 600 frames; the budget is 1 ms.
//   node --import tsx bench/stream.ts [--json]
import { StreamMesh } from '../src/view/stream-mesh';
import { Landing } from '../src/view/landing';
import { Splashes } from '../src/view/splashes';
import type { ParticlesView } from '../src/view/model-types';

const N = 5000;
const K = 12;
const p = {
  count: N,
  px: new Float64Array(N),
  py: new Float64Array(N),
  pz: new Float64Array(N),
  vx: new Float64Array(N),
  vy: new Float64Array(N),
  vz: new Float64Array(N),
  vol: new Float64Array(N).fill(2e-8),
  tracer: new Float64Array(N * K),
  origin: new Int32Array(N),
  tracers: K,
} satisfies ParticlesView;
// three streams falling from 0.3 m: ages spread over the fall
for (let i = 0; i < N; i++) {
  const s = i % 3;
  const age = ((i / 3) % 600) * (0.25 / 600);
  p.origin[i] = s - 1;
  p.px[i] = -0.2 + 0.2 * s + 0.3 * age;
  p.pz[i] = 0.05;
  p.vx[i] = 0.3;
  p.vy[i] = -0.2 - 9.81 * age;
  p.py[i] = 0.3 - 0.2 * age - 0.5 * 9.81 * age * age;
  for (let k = 0; k < K; k++) p.tracer[i * K + k] = k === 3 + s ? 2e-8 : 0;
}
const od = new Float32Array(9 * 3).fill(0.2);
const stream = new StreamMesh(N, 8, new Landing([], new Splashes(), null));
stream.setPrimaryDensities(od, 3);
for (let f = 0; f < 1200; f++) stream.sync(p, 1 / 72);
const t = stream.timing();
const out = { particles: N, tracers: K, stream_js_ms_median: +t.median.toFixed(3), stream_js_ms_p95: +t.p95.toFixed(3), budget_ms: 1, node: process.version };
console.log(process.argv.includes('--json') ? JSON.stringify(out) : `stream JS at ${N} particles: ${out.stream_js_ms_median} ms median, ${out.stream_js_ms_p95} ms p95 (budget 1 ms)`);
