// Shared scaffolding for the lab tests: experiments from plain objects, colour predicates.
import { parseExperimentValue } from '../../src/experiment/index';
import { ExperimentRun, type RunOptions } from '../../src/lab/experiment-run';

export function runOf(file: unknown, opts: RunOptions = {}): ExperimentRun {
  return new ExperimentRun(parseExperimentValue(file, 'test.json'), opts);
}

/** Phenolphthalein pink in linear RGB: green well below red and blue. */
export function isPink(r: number, g: number, b: number): boolean {
  return g < 0.8 * r && g < 0.8 * b;
}

/** Colourless: no channel far below the brightest. */
export function isColourless(r: number, g: number, b: number): boolean {
  const m = Math.max(r, g, b);
  return m > 0 && Math.min(r, g, b) > 0.93 * m;
}

export function bulkRgb(run: ExperimentRun, id: string): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  run.chemistry.container(id).bulkColour(out);
  return out;
}
