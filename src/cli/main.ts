// The `meniscus` command line: `meniscus run FILE [--json] [--dt S] [--until S]` simulates an
// experiment file headless and prints its report. Exit codes: 0 success, 2 invalid file or
// arguments (message on stderr), 1 anything else.

import { parseArgs } from 'node:util';
import { readTextFile } from './read-text';
import { cleanLine, ExperimentError, parseExperiment, quote } from '../experiment/index';
import { ExperimentRun } from '../lab/experiment-run';
import type { LabContainerReport, LabReport } from '../lab/report';
import { lessonMain } from './lesson';
import { replayMain } from './replay';
import { runWithTrace } from './trace';

const USAGE = `usage: meniscus run FILE [--json] [--dt S] [--until S] [--trace OUT.ndjson [--trace-hz N]]
       meniscus lesson FILE [--json] [--seed S] [--until S]
       meniscus replay LOG.json [--json]

  run FILE     simulate the experiment file headless and print its report
  lesson FILE  play a lesson headless through its script on the learner's bench (as the
               browser's ?replay does), give the script's answers, print the result
  --seed S     the learner's seed for a lesson's hidden unknowns (default "guest")
  replay LOG   replay a browser action log (npm run fuzz writes them to artifacts/), check
               the invariants and compare the totals with the browser's (exit 1 if not)
  --json       print one report object (JSON) to stdout
  --dt S       the fixed time step in seconds (default 1/120, between 1e-4 and 0.05)
  --until S    simulate until S seconds (default: the file's until_s)
  --trace OUT  also write a time series to OUT, one JSON line per sample (a progress bar
               on stderr when it is a terminal); --trace-hz N samples per second (default 30)
`;

export class UsageError extends Error {}

/** A decimal number, whole: '' , ' 5', '0x10' and '5 junk' are refused. */
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

function positiveNumber(name: string, raw: string | undefined, min: number, max: number): number | undefined {
  if (raw === undefined) return undefined;
  const v = DECIMAL.test(raw) ? Number(raw) : Number.NaN;
  if (!Number.isFinite(v) || v < min || v > max) throw new UsageError(`--${name}: expected a number between ${min} and ${max}, got ${quote(raw)}`);
  return v;
}

export function main(argv: string[], out: (s: string) => void, err: (s: string) => void): number {
  let parsed: ReturnType<typeof parseArgs>;
  try {
    parsed = parseArgs({
      args: argv,
      allowPositionals: true,
      options: { json: { type: 'boolean' }, dt: { type: 'string' }, until: { type: 'string' }, seed: { type: 'string' }, trace: { type: 'string' }, 'trace-hz': { type: 'string' }, help: { type: 'boolean', short: 'h' } },
    });
  } catch (e) {
    err(`meniscus: ${(e as Error).message}\n${USAGE}`);
    return 2;
  }
  const { values, positionals } = parsed;
  if (values.help) {
    out(USAGE);
    return 0;
  }
  const [cmd, file, ...rest] = positionals;
  if (cmd === 'replay' && file && rest.length === 0) return replayMain(file, !!values.json, out, err);
  if (cmd === 'lesson' && file && rest.length === 0) {
    let until: number | undefined;
    try {
      until = positiveNumber('until', values.until as string | undefined, 0, 3600);
    } catch (e) {
      err(`${(e as Error).message}\n`);
      return 2;
    }
    return lessonMain(file, { json: !!values.json, seed: values.seed as string | undefined, until }, out, err);
  }
  if (cmd !== 'run' || !file || rest.length > 0) {
    err(USAGE);
    return 2;
  }
  try {
    const dt = positiveNumber('dt', values.dt as string | undefined, 1e-4, 0.05);
    const until = positiveNumber('until', values.until as string | undefined, 0, 3600);
    const text = readTextFile(file, err);
    if (text === null) return 2;
    const exp = parseExperiment(text, file);
    const hz = positiveNumber('trace-hz', values['trace-hz'] as string | undefined, 0.01, 10000) ?? 30;
    const run = new ExperimentRun(exp, { dt });
    if (typeof values.trace === 'string') runWithTrace(run, until ?? run.untilS, { path: values.trace, hz, progress: process.stderr.isTTY ? err : null });
    else run.runUntil(until ?? run.untilS);
    const report = run.report();
    out(values.json ? `${JSON.stringify(report, null, 2)}\n` : humanReport(exp.title, report));
    return 0;
  } catch (e) {
    if (e instanceof ExperimentError || e instanceof UsageError) {
      err(`${e.message}\n`);
      return 2;
    }
    err(`meniscus: ${(e as Error).stack ?? String(e)}\n`);
    return 1;
  }
}

/** pH, solids and turbidity of a container's report, when the chemistry gave them. */
function chemLine(c: LabContainerReport): string {
  if (c.pH === null) return '';
  const solids = Object.entries(c.solids_mg)
    .map(([id, mg]) => `${id} ${mg.toFixed(1)} mg`)
    .join(', ');
  const gases = gasText(c.gas_mol);
  return `  pH ${c.pH.toFixed(2)}${c.temperature_C !== null && Math.abs(c.temperature_C - 25) >= 0.05 ? `  ${c.temperature_C.toFixed(1)} °C` : ''}${gases ? `  freed ${gases}` : ''}${solids ? `  solids ${solids}` : ''}${c.turbidity > 0.01 ? `  turbidity ${c.turbidity.toFixed(2)}` : ''}`;
}

/** mL of an ideal gas at 25 °C and 1 atm per mol (the report's gas amounts at the edge, in mL) */
const ML_PER_MOL_GAS = 24465;

/** "CO₂ 78.8 mL, H₂ 2.2 mL": the gases freed, as a learner would collect them */
function gasText(gas_mol: Record<string, number> | undefined): string {
  return Object.entries(gas_mol ?? {})
    .filter(([, n]) => n * ML_PER_MOL_GAS >= 0.05)
    .map(([id, n]) => `${id} ${(n * ML_PER_MOL_GAS).toFixed(1)} mL`)
    .join(', ');
}

/** A solid body: where it is, its mass, and what melted, reacted or plated on it. */
function solidLine(id: string, b: LabReport['solids'][string]): string {
  const changes = [
    b.melted_mL > 0.005 ? `${b.melted_mL.toFixed(2)} mL melted` : '',
    b.reacted_mg > 0.05 ? `${b.reacted_mg.toFixed(1)} mg reacted` : '',
    b.deposit_mg > 0.05 ? `${b.deposit_mg.toFixed(1)} mg plated on it` : '',
  ].filter(Boolean);
  return `  ${cleanLine(id).padEnd(10)} ${b.kind} ${b.in ? `in ${cleanLine(b.in)}` : 'on the bench'}, ${b.mass_g.toFixed(3)} g${changes.length ? `, ${changes.join(', ')}` : ''}`;
}

function humanReport(title: string, r: LabReport): string {
  // the title is the file's: escape any control or bidi character before it reaches a terminal
  const lines = [`${cleanLine(title)} — ${r.time_s.toFixed(2)} s, ${r.steps} steps`];
  for (const [id, c] of Object.entries(r.containers)) {
    lines.push(`  ${id.padEnd(10)} ${c.volume_mL.toFixed(2).padStart(8)} mL  level ${c.level_mm.toFixed(1)} mm  tilt ${c.tilt_deg.toFixed(1)}°  ${c.color}${chemLine(c)}`);
  }
  for (const [id, b] of Object.entries(r.solids)) lines.push(solidLine(id, b));
  const gases = gasText(r.gas_mol);
  if (gases) lines.push(`  gas into the room: ${gases}`);
  const t = r.totals;
  lines.push(`  totals: ${t.in_containers_mL.toFixed(3)} mL in glass, ${t.in_flight_mL.toFixed(3)} in flight, ${t.spilled_mL.toFixed(3)} spilled, drift ${t.drift_mL.toExponential(2)} mL`);
  return `${lines.join('\n')}\n`;
}
