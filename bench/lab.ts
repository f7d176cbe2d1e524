// Benchmark cases of the lab with chemistry (docs/chemistry-in-the-liquid.md), per
// 90 Hz frame: `lab-default` is four beakers — one pouring into another, one stirred, all
// diffusing — each with its Speciator, Sediment and fraction-carrying lattices; `lab-colours`
// adds the view's per-frame work (one container's surface and plane cell colours, round-robin);
// `stir-250mL` is one stirred 250 mL beaker with a dye diffusing; `lab-rest` is the app's own
// free bench (bench-layout.ts) 10 s after it was built, with nothing moving: what a still lab
// costs. Targets: lab-default ≤ 0.6 ms, lab-rest ≤ 0.05 ms.
import { parseExperimentValue } from '../src/experiment/index';
import { benchModel, freeBench } from '../src/lab/bench-layout';
import { ExperimentRun } from '../src/lab/experiment-run';
import type { BenchCase } from './case';

const FRAME = 1 / 90;

function labRun(): ExperimentRun {
  return new ExperimentRun(
    parseExperimentValue(
      {
        title: 'lab-default',
        until_s: 120,
        containers: [
          { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { solution: 'CuSO4', conc_M: 0.05, volume_mL: 200 } },
          { id: 'B', preset: 'beaker-600', position_mm: [150, 0, 0], contents: { solution: 'NH3', conc_M: 1, volume_mL: 100 } },
          { id: 'C', preset: 'beaker-250', position_mm: [0, 0, 200], contents: { mix: [{ solution: 'HCl', conc_M: 0.1, volume_mL: 80 }, { solution: 'phenolphthalein', volume_mL: 0.2 }] } },
          { id: 'D', preset: 'beaker-250', position_mm: [250, 0, 250], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 100 } },
        ],
        droppers: [
          { id: 'base', solution: 'NaOH', conc_M: 0.1 },
          { id: 'ag', solution: 'AgNO3', conc_M: 0.1 },
        ],
        actions: [
          { at_s: 0.2, pour: { from: 'A', into: 'B', tilt_deg: 100, for_s: 60 } },
          { at_s: 0.2, stir: { in: 'C', turns_per_s: 1.5, direction: 'ccw', radius_mm: 15, for_s: 60 } },
          { at_s: 0.2, drip: { from: 'base', into: 'C', drops: 200, interval_s: 0.3 } },
          { at_s: 0.2, drip: { from: 'ag', into: 'D', drops: 100, interval_s: 0.5 } },
        ],
      },
      'lab-default',
    ),
  );
}

function stepper(run: ExperimentRun): () => void {
  let acc = 0;
  const dt = run.world.dt;
  return () => {
    acc += FRAME;
    while (acc >= dt) {
      run.step();
      acc -= dt;
    }
  };
}

function labDefault(): () => void {
  const run = labRun();
  run.runUntil(2); // the pour under way, the stir spun up
  return stepper(run);
}

function labColours(): () => void {
  const run = labRun();
  run.runUntil(2);
  const step = stepper(run);
  const cs = run.world.containers;
  const surf = cs.map((c) => new Float32Array(3 * c.mixing.surface.nx * c.mixing.surface.nz));
  const plane = cs.map((c) => new Float32Array(3 * c.mixing.plane.columns * c.mixing.plane.maxRows));
  let k = 0;
  return () => {
    step();
    const i = k++ % cs.length;
    cs[i].mixing.surfaceColours(surf[i]);
    cs[i].mixing.planeColours(plane[i]);
  };
}

function stir250(): () => void {
  const run = new ExperimentRun(
    parseExperimentValue(
      {
        title: 'stir-250mL',
        until_s: 120,
        containers: [{ id: 'B', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 200 } }],
        droppers: [{ id: 'ink', solution: 'water', color: '#2050c0', drop_mL: 0.5 }],
        actions: [
          { at_s: 0.1, drip: { from: 'ink', into: 'B', drops: 4, interval_s: 0.2 } },
          { at_s: 1, stir: { in: 'B', turns_per_s: 1.5, direction: 'cw', radius_mm: 15, for_s: 100 } },
        ],
      },
      'stir-250mL',
    ),
  );
  run.runUntil(3);
  return stepper(run);
}

function labRest(): () => void {
  const lab = benchModel(freeBench());
  lab.runUntil(10);
  return () => {
    lab.advance(FRAME);
  };
}

export const labCases: BenchCase[] = [
  { name: 'lab-default', frames: 900, setup: labDefault },
  { name: 'lab-colours', frames: 600, setup: labColours },
  { name: 'stir-250mL', frames: 900, setup: stir250 },
  { name: 'lab-rest', frames: 2700, setup: labRest },
];
