// The volumetric pipettes' fillers: the controllers' trigger (src/input/xr-tools.ts) and the
// keyboard's filler keys (KeyboardInput) draw, hold, fill to the mark and deliver. Volumes m³.

import type { ApparatusInput } from './kind';

export const pipetteInput: ApparatusInput = {
  name: 'pipettes',
  build({ model }) {
    return {
      xr: {
        pipetteOf: (id) => {
          const p = model.pipettes.get(id);
          return p ? { mode: p.mode, volume: model.world.container(id).volume, mark: p.markVolume } : null;
        },
        setSuction: (id, mode) => void model.setSuction(id, mode),
      },
      keys: () => ({
        keyboard: {
          pipetteOf: (id) => {
            const p = model.pipettes.get(id);
            return p ? { mode: p.mode } : null;
          },
          setSuction: (id, mode) => void model.setSuction(id, mode),
        },
      }),
    };
  },
};
