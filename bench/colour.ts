// Benchmark cases of colour diffusion and the vortex (MODEL.md §3–4), per 90 Hz frame:
// the 64×64×3 surface lattice alone, and a stirred 64² surface (rod → stir detector → dip,
// spiral waves, rod wake, swirl advection and boosted diffusion of the lattice and the plane);
// the -32 variants show the cost of a 32² colour lattice (cost ∝ cells × sub-steps ∝ 1/d⁴).
import { InteriorPlane } from '../src/liquid/colour/interior-plane';
import { SurfaceLattice, VISUAL_DIFFUSIVITY } from '../src/liquid/colour/surface-lattice';
import { diffusionBoost } from '../src/liquid/vortex/diffusion-boost';
import { fillDipField, fillRankineFaceVelocity } from '../src/liquid/vortex/rankine';
import { applyRodWake } from '../src/liquid/vortex/rod-wake';
import { SpiralWaves } from '../src/liquid/vortex/spiral-waves';
import { StirDetector } from '../src/liquid/vortex/stir-detector';
import type { BenchCase } from './case';

const FRAME = 1 / 90;
/** a 250 mL beaker's inner radius, m */
const R = 0.035;
function disc(N: number, D_CELL: number): Uint8Array {
  const m = new Uint8Array(N * N);
  for (let iz = 0; iz < N; iz++) {
    for (let ix = 0; ix < N; ix++) {
      const x = (ix + 0.5) * D_CELL - R;
      const z = (iz + 0.5) * D_CELL - R;
      m[ix + N * iz] = x * x + z * z <= R * R ? 1 : 0;
    }
  }
  return m;
}

function lattice(N: number): SurfaceLattice {
  const d = (2 * R) / N;
  const l = new SurfaceLattice({ nx: N, nz: N, cell: d, layers: 3, channels: 3, mask: disc(N, d) });
  l.fill(1, [0.9, 0.9, 0.95]);
  const s = N / 64;
  for (let iz = Math.floor(28 * s); iz < 36 * s; iz++) for (let ix = Math.floor(48 * s); ix < 56 * s; ix++) l.inject(ix, iz, 0, 5, [0.8, 0.05, 0.1]);
  return l;
}

function diffuse(N: number): () => () => void {
  return () => {
    const l = lattice(N);
    return () => l.step(FRAME, VISUAL_DIFFUSIVITY);
  };
}

function stirLattice(N: number): () => () => void {
  return () => stirScene(N);
}

function stirScene(N: number): () => void {
  const D_CELL = (2 * R) / N;
  const l = lattice(N);
  const plane = new InteriorPlane({ radius: R, columns: N, rowHeight: 2 * D_CELL, maxHeight: 0.09, channels: 3, level: 0.06 });
  plane.fill(1, [0.9, 0.9, 0.95]);
  const stir = new StirDetector({ radius: R });
  const waves = new SpiralWaves({ radius: R });
  const u = new Float64Array(N * N);
  const w = new Float64Array(N * N);
  const z = new Float64Array(N * N);
  let theta = 0;
  let facesFor = -1;
  let prevX = 0.015;
  let prevZ = 0;
  return () => {
    // the rod: 1.5 turns/s counter-clockwise at 15 mm from the axis
    theta += 2 * Math.PI * 1.5 * FRAME;
    const x = 0.015 * Math.cos(theta);
    const zr = -0.015 * Math.sin(theta);
    stir.update(FRAME, x, zr, true);
    const omega = stir.omega;
    fillDipField(l.mask, N, N, D_CELL, R, R, omega, stir.a, R, z);
    waves.step(FRAME, omega, stir.a);
    waves.excite(x, zr, 2e-4, 0.004);
    waves.resampleOnto(l.mask, N, N, D_CELL, R, R, z);
    applyRodWake(z, l.mask, N, N, D_CELL, x + R, zr + R, (x - prevX) / FRAME, (zr - prevZ) / FRAME, 0.003, FRAME);
    prevX = x;
    prevZ = zr;
    // the face field is linear in Ω: recompute it (for Ω = 1) only when a has moved
    if (Math.abs(stir.a - facesFor) > 0.02 * facesFor) {
      fillRankineFaceVelocity(l.mask, N, N, D_CELL, R, R, 1, stir.a, u, w);
      facesFor = stir.a;
    }
    l.advectFaces(u, w, FRAME, stir.Omega);
    const D = VISUAL_DIFFUSIVITY * diffusionBoost(omega);
    l.step(FRAME, D);
    plane.step(FRAME, D);
    plane.couple(l, R, R, 5, FRAME);
  };
}

export const colourCases: BenchCase[] = [
  { name: 'diffuse-64', frames: 400, setup: diffuse(64) },
  { name: 'stir-lattice', frames: 400, setup: stirLattice(64) },
  { name: 'diffuse-32', frames: 400, setup: diffuse(32) },
  { name: 'stir-lattice-32', frames: 400, setup: stirLattice(32) },
];
