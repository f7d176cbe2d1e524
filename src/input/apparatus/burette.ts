// The burettes' stopcocks: turned by the mouse's wheel or a drag on the handle and by touch
// (src/input/stopcock-control.ts), by the controllers and hands (src/input/xr-tools.ts), and by the
// keyboard (KeyboardInput's stopcock keys). Opening 0 (closed) … 1 (fully open).

import type { BuretteViewPart } from '../../view/apparatus/burette';
import { StopcockControl } from '../stopcock-control';
import type { ApparatusInput } from './kind';

export const buretteInput: ApparatusInput<BuretteViewPart> = {
  name: 'burettes',
  build({ model, dom, camera }, drawn) {
    const stopcocks = drawn?.stopcocks ?? [];
    const openOf = (id: string) => model.burettes.get(id)?.open ?? 0;
    const setOpen = (id: string, o: number) => void model.setStopcock(id, o);
    if (stopcocks.length) new StopcockControl(dom, camera, stopcocks, openOf, setOpen);
    return {
      xr: { stopcocks, openOf, setOpen },
      keys: () => ({
        keyboard: {
          stopcockOf: (id) => {
            const b = model.burettes.get(id);
            return b ? { open: b.open, drops: b.drops } : null;
          },
          setStopcock: (id, open) => void model.setStopcock(id, open),
        },
      }),
    };
  },
};
