// The burettes' stopcocks, drawn on each burette's scale (src/view/instruments.ts); their handles
// are what the mouse, the controllers and the hands turn (src/input/apparatus/burette.ts).
// Units: m.

import type { Object3D } from 'three';
import type { ApparatusView, ApparatusViewPart } from './kind';

export interface BuretteViewPart extends ApparatusViewPart {
  /** each drawn stopcock's handle, by burette id, in the model's order */
  readonly stopcocks: readonly { readonly id: string; readonly handle: Object3D }[];
}

export const buretteView: ApparatusView<BuretteViewPart> = {
  name: 'burettes',
  build({ model, scene }) {
    const stopcocks: { id: string; handle: Object3D }[] = [];
    for (const b of model.burettes.values()) {
      const mesh = scene.addStopcock(b);
      if (mesh) stopcocks.push({ id: b.id, handle: mesh.group });
    }
    return { stopcocks };
  },
};
