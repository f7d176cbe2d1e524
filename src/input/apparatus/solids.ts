// The solid bodies: picked up, carried and let go like the other props (a grabbable each, named
// in the current language), falling where let go. Positions m.

import type { Label } from '../../lab/layout';
import { Quat } from '../../liquid/math/quat';
import { Vec3 } from '../../liquid/math/vec3';
import type { ApparatusInput } from './kind';

const SOLID_KEY = { ice: 'glass.ice', marble: 'glass.marble', zinc: 'glass.zinc', iron: 'glass.iron', 'stir-bar': 'glass.stirBar' } as const;

export const solidsInput: ApparatusInput = {
  name: 'solids',
  build({ model, addGrabbable }) {
    for (const b of model.world.solids.bodies) {
      const label: Label = { key: SOLID_KEY[b.kind] };
      const p = new Vec3();
      const q = new Quat();
      model.poseOf(b.id, p, q);
      addGrabbable({ id: b.id, kind: 'solid', position: p, orientation: q, grabHeight: 0 }, label);
    }
    return null;
  },
};
