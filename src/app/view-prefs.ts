// The learner's comfort preferences in the 3-D view, followed from the preferences
// store: reduced motion draws calmer waves (src/view/view-comfort.ts scales the surface meshes'
// displacement; the model's heightfield is unchanged) — the desktop camera has no easing to
// turn off (it moves with the pointer at once) and the VR turn is a snap; high contrast shows
// strong two-tone outlines on every glass, the held or focused glass or prop in yellow
// (src/view/outlines.ts). View-only: nothing here writes the model.

import { type Camera, Vector3 } from 'three';
import { Outlines } from '../view/outlines';
import { REDUCED_MOTION_WAVE_SCALE, viewComfort } from '../view/view-comfort';
import type { LabView } from '../view/lab-view';
import type { PreferencesStore } from './preferences';

const _eye = new Vector3();

export class ViewPrefs {
  readonly outlines = new Outlines();

  constructor(
    private readonly view: Pick<LabView, 'renderer' | 'camera' | 'containers' | 'props'>,
    store: PreferencesStore,
  ) {
    const apply = () => {
      const p = store.get();
      viewComfort.waveScale = p.reducedMotion ? REDUCED_MOTION_WAVE_SCALE : 1;
      this.outlines.visible = p.highContrast;
    };
    store.subscribe(apply);
    apply();
  }

  /** Per frame, before the render: the outlines face the eye; `focused` is the held or focused object. */
  frame(focused: string | null): void {
    const v = this.view;
    const cam: Camera = v.renderer.xr.isPresenting ? v.renderer.xr.getCamera() : v.camera;
    cam.getWorldPosition(_eye);
    this.outlines.update(v.containers, _eye, focused);
    this.outlines.updateProps(v.props, _eye, focused);
  }
}
