// The stoppered volumetric flasks: a held one is inverted once by the controller's trigger
// (src/input/xr-tools.ts), through the model's invert.

import type { ApparatusInput } from './kind';

export const volFlaskInput: ApparatusInput = {
  name: 'vol-flasks',
  build({ model }) {
    return { xr: { invert: (id) => model.invert(id) } };
  },
};
