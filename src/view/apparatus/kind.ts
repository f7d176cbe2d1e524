// What a kind of apparatus is to the view: a module (src/view/apparatus/<kind>.ts, named as the
// kind's model folder src/lab/apparatus/<kind>/) that builds what the kind draws from the model
// and a narrow scene, and keeps it in step each frame. The app builds every registered kind's
// part (registry.ts) and calls their syncs from one loop. Units: SI (m, s).

import type { Object3D } from 'three';
import type { LabModel } from '../../lab/lab-model';
import type { StopcockMesh, StopcockView } from '../instruments';
import type { GasView } from '../bubbles-view';

/** What a view part may add to the drawn lab (LabView fits it as it is). */
export interface ApparatusScene {
  /** adds an object drawn in the lab's frame */
  addStatic(obj: Object3D): void;
  /** adds a prop a hand can take: drawn where its grabbable is; `pickable`: the mouse can pick it (meshes carry userData.pickId) */
  addProp(id: string, obj: Object3D, pickable: boolean): void;
  /** draws a burette's stopcock on its scale; null where the glass has no scale to carry it */
  addStopcock(view: StopcockView): StopcockMesh | null;
  /** the group each glass is drawn in, by container id */
  readonly containers: ReadonlyMap<string, { readonly group: Object3D }>;
}

export interface ApparatusViewContext {
  readonly model: LabModel;
  readonly scene: ApparatusScene;
  /** the chemistry's displays when `model` is the replica of a model on another thread (src/lab/mirror); null: read the model's own chemistry */
  readonly displays: GasView | null;
}

/** What a frame tells the view parts. */
export interface ApparatusViewFrame {
  /** lab seconds this frame stands for: the frame's time, capped as the model's clock caps it, times the lab's speed */
  readonly labDt: number;
  /** the model's time, s */
  readonly time: number;
}

/** A kind's drawn part on one bench. */
export interface ApparatusViewPart {
  sync?(frame: ApparatusViewFrame): void;
}

export interface ApparatusView<P extends ApparatusViewPart = ApparatusViewPart> {
  /** the model kind's name (its registry line's kind.name) */
  readonly name: string;
  /** the kind's part on this bench; null where it has nothing to draw */
  build(ctx: ApparatusViewContext): P | null;
}
