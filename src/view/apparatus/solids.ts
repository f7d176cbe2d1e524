// The solid bodies (ice, marble, zinc, iron, the stir bar), drawn as props (src/view/solids-view.ts):
// posed as their grabbables each frame by the lab, and here sized as they melt and coated with
// the copper plated on them. Units: m, m², mg.

import type { Object3D } from 'three';
import { setSolidCoating, setSolidSize, solidMesh } from '../solids-view';
import type { ApparatusView } from './kind';

export const solidsView: ApparatusView = {
  name: 'solids',
  build({ model, scene }) {
    const bodies = model.world.solids.bodies;
    if (!bodies.length) return null;
    const props: Object3D[] = [];
    for (const b of bodies) {
      const o = solidMesh(b.id, b.kind, b.size0);
      scene.addProp(b.id, o, true);
      props.push(o);
    }
    const sync = () =>
      bodies.forEach((b, i) => {
        setSolidSize(props[i], b.size);
        if (b.deposit > 0) setSolidCoating(props[i], b.deposit, b.area);
      });
    sync();
    return { sync };
  },
};
