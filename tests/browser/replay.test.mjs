// One model, one script driver: a lesson's script replayed in the browser
// (?lesson=…&replay=8, the model driven by the ScriptDriver at 8× lab speed) and the same lesson
// played headless by the CLI (`meniscus lesson FILE --until T`) give the same report: the liquid
// bit for bit (volumes, levels, waves, colour mass, vortex, totals, step count) and the lesson
// state — the drops, pours and stirring of the script behave the same in both. The chemistry
// (pH, species, solids) is solved from those same bits, but its Newton solver warm-starts from
// whenever it last ran, and the browser's view asks for colours at other moments than the CLI,
// so it agrees to the solver's tolerance (1e-9 relative) rather than to the last bit.

import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { assert, openLab } from './harness.mjs';

const repo = join(import.meta.dirname, '..', '..');

/** The report without its wall-clock timings (step_ms_*), which differ by machine. */
function physics(r) {
  const { diagnostics, ...rest } = r;
  const { step_ms_median, step_ms_p99, ...d } = diagnostics;
  return { ...rest, diagnostics: d };
}

/** chemistry fields: solved from the liquid's bits to the solver's tolerance */
const CHEMISTRY = new Set(['pH', 'species_mol_L', 'solids_mg', 'solids_settled_mg', 'ionic_strength', 'turbidity']);
const CHEM_REL = 1e-9;
let worstChem = 0;

function firstDifference(a, b, path = '', chem = false) {
  if (Object.is(a, b)) return null;
  if (chem && typeof a === 'number' && typeof b === 'number') {
    const rel = Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b), 1e-30);
    worstChem = Math.max(worstChem, rel);
    return rel <= CHEM_REL ? null : `${path}: browser ${a}, CLI ${b} (relative ${rel.toExponential(2)})`;
  }
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return `${path}: browser ${JSON.stringify(a)}, CLI ${JSON.stringify(b)}`;
  for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
    const d = firstDifference(a[k], b[k], `${path}.${k}`, chem || CHEMISTRY.has(k));
    if (d) return d;
  }
  return null;
}

async function compare(context, url, id, file) {
  const { page } = await openLab(context, url, `?lesson=${id}&replay=8&lang=en`);
  await page.waitForFunction(() => !window.meniscus.scripted(), null, { timeout: 120_000 });
  const browser = await page.evaluate(() => ({ report: window.meniscus.report(), lesson: window.meniscus.lesson() }));
  await page.close();
  const t = browser.report.time_s;
  const out = execFileSync(process.execPath, [join(repo, 'bin', 'meniscus.mjs'), 'lesson', join(repo, 'lessons', file), '--json', '--until', String(t)], { encoding: 'utf8', maxBuffer: 1 << 26 });
  const cli = JSON.parse(out);
  assert(cli.report.steps === browser.report.steps, `${id}: the CLI ran ${cli.report.steps} steps, the browser ${browser.report.steps}`);
  const diff = firstDifference(physics(browser.report), physics(cli.report));
  assert(diff === null, `${id}: the browser's ?replay and the CLI differ at ${diff}`);
  const steps = (s) => s.steps.map((x) => [x.id, x.done, x.completedAt_s]);
  assert(JSON.stringify(steps(browser.lesson)) === JSON.stringify(cli.result.step_times), `${id}: the lesson steps were completed at other times: browser ${JSON.stringify(steps(browser.lesson))}, CLI ${JSON.stringify(cli.result.step_times)}`);
  const vols = Object.entries(cli.report.containers)
    .map(([k, c]) => `${k} ${c.volume_mL.toFixed(2)} mL`)
    .join(', ');
  console.log(`     ${id}: ${browser.report.steps} steps (${t.toFixed(2)} s), the liquid bit for bit: ${vols}; steps done at ${JSON.stringify(browser.lesson.steps.map((s) => s.completedAt_s))} s; chemistry within ${worstChem.toExponential(1)}`);
  worstChem = 0;
}

export async function replayInTheBrowserEqualsTheCli({ context, url }) {
  // precipitation: drops from a dropper; colour-mixing: pours and stirring
  await compare(context, url, 'precipitation', '04-precipitation.json');
  await compare(context, url, 'colour-mixing', '01-colour-mixing.json');
}
