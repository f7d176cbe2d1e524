// Saving and restoring a running lab (autosave, reload): the world's conserved state
// (src/liquid/snapshot.ts) plus a label of the bench it belongs to, so a save from one lesson
// is never restored onto another. Chemistry is derived from the tracers and re-solved, cold,
// after a restore. Taking a snapshot is a pure read: it changes nothing the step reads. Errors
// name the field.

import { restoreWorld, SnapshotError, snapshotWorld, type WorldSnapshot } from '../liquid/snapshot';
import type { LiquidWorld } from '../liquid/world';
import type { InstrumentsSnapshot } from './instruments/instruments';
import type { LabChemistry } from './lab-chemistry';

export interface LabSnapshot {
  kind: 'meniscus-lab';
  /** which bench (lesson id, experiment title, or 'explore') */
  bench: string;
  savedAt: string;
  world: WorldSnapshot;
  /** the burettes' stopcocks: opening, the hanging drop (m³, part of the burette's volume), drops fallen; absent on a bench without burettes */
  stopcocks?: Record<string, { open: number; pendant: number; drops: number }>;
  /** the instruments: probes' glasses and tips, electrodes, calibrations, the last strips; absent on a bench without instruments */
  instruments?: InstrumentsSnapshot;
  /** each glass's gas accounts: per gas, [mol in the air above it, mol it released in all]; absent on a bench whose liquids release no gas */
  gas?: Record<string, Record<string, [number, number]>>;
  /** the hot plates' stirrers, rpm; absent on a bench without plates */
  stirrers?: Record<string, number>;
  /** the hot plates' heaters: setting (null: off) and the top's temperature, °C; absent on a bench without plates */
  hotplates?: Record<string, { set_C: number | null; surface_C: number }>;
}

export function snapshotLab(world: LiquidWorld, bench: string, now = new Date()): LabSnapshot {
  return { kind: 'meniscus-lab', bench, savedAt: now.toISOString(), world: snapshotWorld(world) };
}

/** Restores `raw` onto a lab built for `bench`; throws SnapshotError naming the field if it does not fit. */
export function restoreLab(world: LiquidWorld, chemistry: LabChemistry | null, bench: string, raw: unknown): void {
  if (typeof raw !== 'object' || raw === null) throw new SnapshotError('(root)', 'expected an object');
  const o = raw as Record<string, unknown>;
  if (o.kind !== 'meniscus-lab') throw new SnapshotError('kind', `expected "meniscus-lab"`);
  if (o.bench !== bench) throw new SnapshotError('bench', `saved for ${JSON.stringify(o.bench)}, this bench is ${JSON.stringify(bench)}`);
  try {
    restoreWorld(world, o.world);
  } catch (e) {
    if (e instanceof SnapshotError) throw new SnapshotError(`world.${e.path}`, e.message.slice(e.path.length + 2));
    throw e;
  }
  chemistry?.restart();
}

export { SnapshotError };
