// window.meniscusAccess: a read-only hook for the accessibility tests, beside
// window.meniscus (src/app/test-hook.ts): the waves a glass's surface mesh draws against the
// model's, the high-contrast outlines shown, the VR preferences panel's state and button
// points, and the VR caption strip's words. Every getter returns plain JSON; nothing here writes the model or the preferences.
// Test-only, installed with window.meniscus by the lazily loaded test hook.

import type { Mesh, ShaderMaterial } from 'three';
import type { LabView } from '../view/lab-view';
import type { VrPreferences } from './vr-preferences';
import type { ViewPrefs } from './view-prefs';
import type { CaptionBoard } from '../view/caption-board';

export interface AccessHook {
  /** the largest surface displacement the mesh draws and the model's, mm (over the wet cells) */
  surface(id: string): { shown_mm: number; model_mm: number } | null;
  /** whether the high-contrast outlines are on, how many glasses show one, and the held or focused prop outlined */
  outlines(): { visible: boolean; shown: number; prop: string | null };
  /** the VR preferences panel: open or not, its rows, and each button's scene point (m) */
  vrPanel(): ReturnType<VrPreferences['state']>;
  /** the VR caption strip: shown or not, and its words */
  captions(): { visible: boolean; text: string };
}

declare global {
  interface Window {
    meniscusAccess?: AccessHook;
  }
}

export function installAccessHook(labView: Pick<LabView, 'containers'>, view: ViewPrefs, vr: VrPreferences, captions: CaptionBoard): void {
  const hook: AccessHook = {
    surface(id) {
      const m = labView.containers.get(id);
      if (!m) return null;
      const mesh = m.group.children.find((c) => (c as Mesh).isMesh && ((c as Mesh).material as ShaderMaterial).uniforms?.uHeights) as Mesh<never, ShaderMaterial> | undefined;
      const data = mesh?.material.uniforms.uHeights.value?.image?.data as Float32Array | undefined;
      if (!data) return null;
      const { heights, mask } = m.container.surface;
      let shown = 0;
      let model = 0;
      for (let i = 0; i < mask.length; i++) {
        if (!mask[i]) continue;
        shown = Math.max(shown, Math.abs(data[2 * i]));
        if (Number.isFinite(heights[i])) model = Math.max(model, Math.abs(heights[i]));
      }
      return { shown_mm: shown * 1e3, model_mm: model * 1e3 };
    },
    outlines: () => ({ visible: view.outlines.visible, shown: view.outlines.shown, prop: view.outlines.focusedProp }),
    vrPanel: () => vr.state(),
    captions: () => ({ visible: captions.mesh.visible, text: captions.text }),
  };
  Object.defineProperty(window, 'meniscusAccess', { value: Object.freeze(hook), configurable: true });
}
