// The lab's report: one declared type for everything a run reports — per container
// the liquid (volume, level, capacity, tilt, waves), its colour mixing and vortex (the liquid
// layer's ContainerReport) and its chemistry; the totals and the diagnostics. The
// CLI's JSON, the lesson checks and the browser's test hook all read this type, so renaming a
// field breaks the build, not a lesson at run time. Units at the edge: mL, mm, degrees, mg,
// mol/L, sRGB hex; the instruments in pH, °C and g.

import type { SolveStatus } from '../chem/index';
import { linearToHex } from '../liquid/math/srgb';
import { type ContainerReport, type WorldReport, worldReport } from '../liquid/report';
import type { LiquidWorld } from '../liquid/world';
import { balanceReading, glassMass, liquidMass } from './instruments/balance';
import type { Instruments, InstrumentsReport } from './instruments/instruments';
import type { LabChemistry } from './lab-chemistry';
import type { PuddleReport } from './puddle-chemistry';
import type { Heaters, HotplateReport } from './hotplate';
import type { GasReport } from './container-kinetics';
import { type SolidReport, solidsReport } from './solids-lab';
import { funnelStandsIn, isFunnel } from './funnel';

/** A container's chemistry. */
export interface ChemistryReport {
  /** null for an empty glass */
  pH: number | null;
  /** the main species (at most 10, above 1 µmol/L), mol/L */
  species_mol_L: Record<string, number>;
  /** precipitate, suspended and settled, mg */
  solids_mg: Record<string, number>;
  /** of which settled at the bottom, mg */
  solids_settled_mg: Record<string, number>;
  /** mol/L */
  ionic_strength: number;
  /** the liquid's temperature, °C to 0.01 (heat.ts; null for an empty glass) */
  temperature_C: number | null;
  /** 0..1: how much the suspended solid clouds the liquid */
  turbidity: number;
  chem_status: SolveStatus;
}

/** One container: the liquid's report, its colour from the chemistry, and its chemistry. */
export type LabContainerReport = ContainerReport &
  ChemistryReport & {
    /** an electronic balance under the glass: the glass plus its contents, g to 0.01 (src/lab/instruments/balance.ts, approximate for solutions) */
    balance_g: number;
    /** a funnel: the glass it stands in (its stem in that glass's mouth), or null (funnel.ts); absent for other glass */
    stands_in?: string | null;
  } & Partial<GasReport>;

export interface LabReport extends Omit<WorldReport, 'containers'> {
  containers: Record<string, LabContainerReport>;
  /** the pH meters, thermometers and pH strips */
  instruments: InstrumentsReport;
  /** the puddle on the bench, mixed as a whole: volume, wetted area, pH, colour (puddle-chemistry.ts) */
  puddle: PuddleReport;
  /** the hot plates' heaters: setting, top temperature, the glasses on each */
  hotplates: Record<string, HotplateReport>;
  /** the solid bodies: glass, pose, size, mass, wetted area, melt (solids-lab.ts) */
  solids: Record<string, SolidReport>;
  /** mol of each gas in the room's air: released by the liquids and not dissolved elsewhere ({} when no liquid can release one) */
  gas_mol: Record<string, number>;
}

/** The world's report plus each container's chemistry, its colour taken from the absorption spectra of what it holds. */
export function labReport(world: LiquidWorld, chemistry: LabChemistry, instruments?: Instruments, heaters?: Heaters): LabReport {
  // a pure read: nothing here solves or steps the model (the chemistry shows its last scheduled
  // solve), so when and how often a view asks for a report never changes the run
  const r = worldReport(world);
  const containers: Record<string, LabContainerReport> = Object.create(null);
  for (const cc of chemistry.containers) {
    const id = cc.container.id;
    const { color_linear: rgb, ...chem } = cc.report();
    const balance_g = balanceReading(glassMass(cc.container.shape) + liquidMass(cc.container.volume, cc.amounts()));
    const gas = cc.kinetics?.gas_mol.length ? cc.kinetics.report() : null;
    containers[id] = { ...r.containers[id], ...chem, color: linearToHex(rgb[0], rgb[1], rgb[2]), balance_g, ...gas };
    if (isFunnel(cc.container.shape)) containers[id].stands_in = funnelStandsIn(cc.container, world.containers);
  }
  const gas_mol: Record<string, number> = {};
  const rates = chemistry.rates;
  if (rates) {
    const tot = chemistry.gasTotals();
    rates.gases.forEach((g, i) => {
      gas_mol[g] = tot[i];
    });
  }
  return { ...r, containers, instruments: instruments?.report() ?? { ph_meters: {}, thermometers: {}, ph_strips: {} }, gas_mol, hotplates: heaters?.report(chemistry) ?? {}, solids: solidsReport(world), puddle: chemistry.puddle.report() };
}
