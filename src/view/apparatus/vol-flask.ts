// The stoppered volumetric flasks, drawn turning over each time the model inverts one
// (src/view/inversion-view.ts draws the turn). Units: m, s.

import type { Object3D } from 'three';
import { hasStopper } from '../../lab/vol-flask';
import { InversionView } from '../inversion-view';
import type { ApparatusView } from './kind';

export const volFlaskView: ApparatusView = {
  name: 'vol-flasks',
  build({ model, scene }) {
    const flasks = new Map<string, { group: Object3D; height: number }>();
    for (const c of model.world.containers) {
      const m = scene.containers.get(c.id);
      if (m && hasStopper(c.shape)) flasks.set(c.id, { group: m.group, height: c.shape.profile.height });
    }
    if (!flasks.size) return null;
    const view = new InversionView(flasks, (id) => model.inversions.get(id) ?? 0);
    return { sync: (f) => view.sync(f.labDt) };
  },
};
