/**
 * The stockroom as an API: look up a catalogue entry by id and make a Solution of it.
 * Units: conc_M in mol/L of the formula unit, volume_mL in mL (converted to L inside).
 */
import { z } from 'zod';
import { STOCKROOM, type StockData } from './data/stockroom';
import { Solution } from './solution';

export type { StockData } from './data/stockroom';
export const STOCK_IDS: readonly string[] = STOCKROOM.map((s) => s.id);
const byId = new Map(STOCKROOM.map((s) => [s.id, s]));

/** The catalogue entry for `id`; throws an Error naming the id when it is unknown. */
export function stock(id: string): StockData {
  const entry = byId.get(id);
  if (!entry) throw new Error(`Unknown stockroom solution "${id}". Known ids: ${STOCK_IDS.join(', ')}`);
  return entry;
}

/** A Solution of `volume_mL` of stock `id` at `conc_M` (default: the catalogue's). */
export function makeStock(id: string, amount: { readonly volume_mL: number; readonly conc_M?: number }): Solution {
  const entry = stock(id);
  const { volume_mL, conc_M } = amount;
  const c = conc_M ?? entry.defaultConc_M;
  if (!(c >= 0) || !Number.isFinite(c)) throw new Error(`Stock "${id}": conc_M must be finite and ≥ 0, got ${conc_M}`);
  if (!(volume_mL >= 0) || !Number.isFinite(volume_mL)) throw new Error(`Stock "${id}": volume_mL must be finite and ≥ 0, got ${volume_mL}`);
  const v = volume_mL * 1e-3;
  const amounts: Record<string, number> = {};
  for (const [comp, n] of Object.entries(entry.composition)) amounts[comp] = n * c * v;
  return Solution.fromAmounts(v, amounts);
}

/** Experiment-file `contents`: one stock solution, or a mixture made up before the run. */
const stockRefSchema = z.object({
  solution: z.string(),
  conc_M: z.number().nonnegative().finite().optional(),
  volume_mL: z.number().nonnegative().finite(),
});
export const contentsSchema = z.union([stockRefSchema, z.object({ mix: z.array(stockRefSchema).min(1) })]);
export type Contents = z.infer<typeof contentsSchema>;

/** Parse experiment `contents` JSON into a Solution (throws on unknown ids or bad numbers). */
export function solutionFromContents(json: unknown): Solution {
  const c = contentsSchema.parse(json);
  const parts = 'mix' in c ? c.mix : [c];
  const out = Solution.empty();
  for (const p of parts) out.add(makeStock(p.solution, p));
  return out;
}
