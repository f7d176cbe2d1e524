// The solid bodies (ice, marble, metals, the stir bar): where one is — in which glass, floating
// or on the bottom — how much of an ice cube has melted, and the copper plated on a metal. mL, mg.

import type { SolidReport } from '../../lab/solids-lab';
import { fmtVolume } from '../volume-text';
import type { ApparatusDescription, Translate } from './kind';

/** a metal is described as coppered from this much plated copper, mg */
const COPPERED_MG = 0.5;

/** A solid body's state; `nameOf` names a glass. */
export function solidState(b: SolidReport, t: Translate, nameOf: (id: string) => string): string {
  const parts: string[] = [];
  if (b.in) parts.push(t(b.submerged_fraction > 0 && b.submerged_fraction < 0.995 ? 'a11y.floatingIn' : 'a11y.inGlass', { target: nameOf(b.in) }));
  if (b.melted_mL >= 0.05) parts.push(t('a11y.melted', { volume: fmtVolume(b.melted_mL) }));
  if (b.deposit_mg >= COPPERED_MG) parts.push(t('a11y.coppered'));
  return parts.join(t('a11y.separator'));
}

export const solidsDescription: ApparatusDescription = {
  name: 'solids',
  build: ({ t, nameOf }) => ({
    state: (id, r) => {
      const body = r?.solids[id];
      return body ? solidState(body, t, nameOf) : null;
    },
  }),
};
