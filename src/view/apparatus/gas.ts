// Gas bubbles, the froth of their hold-up and the delivery tubes (src/view/bubbles-view.ts),
// on a bench where some liquid can release a gas. Units: m, s.

import { BubblesView } from '../bubbles-view';
import type { ApparatusView } from './kind';

export const gasView: ApparatusView = {
  name: 'gas',
  build({ model, scene, displays }) {
    if (!model.chemistry.rates || model.chemistry.rates.gases.length === 0) return null;
    const chem = model.chemistry;
    const gas = displays ?? { kinetics: (i: number) => chem.containers[i].kinetics, tubeOf: (id: string) => chem.tubeOf(id) };
    const view = new BubblesView(model, gas);
    scene.addStatic(view.group);
    return { sync: (f) => view.sync(f.labDt) };
  },
};
