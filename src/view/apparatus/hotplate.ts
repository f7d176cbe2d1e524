// The hot plates and their stirrers: each plate's body (src/view/solids-view.ts), and the heaters'
// glow, lamp and display (src/view/heater-view.ts), which follow each plate's setting and its top's
// temperature. Units: m, s, °C.

import { HOTPLATE } from '../../lab/layout';
import { PLATE_HALF_WIDTH } from '../../lab/solids-lab';
import { HeaterView } from '../heater-view';
import { hotplateMesh } from '../solids-view';
import type { ApparatusView } from './kind';

export const hotplateView: ApparatusView = {
  name: 'hotplates',
  build({ model, scene }) {
    for (const p of model.stirrers.plates.values()) {
      const m = hotplateMesh(p.id, PLATE_HALF_WIDTH, p.id === HOTPLATE.id ? HOTPLATE.thickness : Math.max(0.004, p.position.y));
      m.position.set(p.position.x, p.position.y, p.position.z);
      scene.addStatic(m);
    }
    if (!model.heaters.plates.size) return null;
    const view = new HeaterView(model.heaters);
    scene.addStatic(view.group);
    return { sync: (f) => view.sync(f.time) };
  },
};
