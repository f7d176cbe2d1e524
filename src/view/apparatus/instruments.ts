// The instruments: the pH meter's display and probe, the thermometer, the strips and their chart
// (src/view/instruments-view.ts); their probes and strips are what the mouse takes
// (src/input/apparatus/instruments.ts). Units: m.

import type { InstrumentTarget } from '../instruments-view';
import { InstrumentsView } from '../instruments-view';
import type { ApparatusView, ApparatusViewPart } from './kind';

export interface InstrumentsViewPart extends ApparatusViewPart {
  /** the probes and strips the mouse can take */
  readonly targets: readonly InstrumentTarget[];
}

export const instrumentsView: ApparatusView<InstrumentsViewPart> = {
  name: 'instruments',
  build({ model, scene }) {
    const inst = model.instruments;
    if (inst.meters.size + inst.thermometers.size + inst.strips.size === 0) return null;
    const world = model.world;
    const view = new InstrumentsView({ instruments: inst, glassPoint: (id, l, out) => world.hasContainer(id) && !!world.container(id).toWorld(l, out) });
    scene.addStatic(view.group);
    return { targets: view.targets, sync: () => view.sync() };
  },
};
