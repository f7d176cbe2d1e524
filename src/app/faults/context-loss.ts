// WebGL context loss and restore. three.js's renderer already calls
// preventDefault() on `webglcontextlost` (so the browser may restore the context) and rebuilds
// its GPU state on `webglcontextrestored`; every geometry and texture is uploaded again on the
// next render. The lab keeps stepping the model meanwhile (render() is a no-op while the context
// is lost), so the lab state is untouched. Here: a notice while the picture is gone, and the
// dynamic textures marked for upload again when the context comes back.

import type { Object3D, WebGLRenderer } from 'three';
import type { Notices } from './notice';

export interface ContextLossState {
  lost: number;
  restored: number;
  readonly isLost: boolean;
}

export function watchContextLoss(renderer: WebGLRenderer, scene: Object3D, notices: Notices, text: { lost: () => string }): ContextLossState {
  const canvas = renderer.domElement;
  const state = { lost: 0, restored: 0, isLost: false };
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault();
    state.lost++;
    state.isLost = true;
    notices.set('context', text.lost());
  });
  canvas.addEventListener('webglcontextrestored', () => {
    state.restored++;
    state.isLost = false;
    // textures whose data lives in JS (heights, colour lattices) upload again on next use
    scene.traverse((o) => {
      const m = (o as { material?: { uniforms?: Record<string, { value: unknown }> } }).material;
      for (const u of Object.values(m?.uniforms ?? {})) {
        const tex = u.value as { isTexture?: boolean; needsUpdate?: boolean } | null;
        if (tex?.isTexture) tex.needsUpdate = true;
      }
    });
    notices.set('context', null);
  });
  return state;
}
