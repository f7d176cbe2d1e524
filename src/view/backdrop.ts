// What is behind the liquid, for refraction (the surface refracts what is behind
// it): once a frame, at the high quality level on a desktop screen, the scene is drawn without
// the containers' liquid and glass into a half-resolution target. The liquid's shaders then
// trace the eye's ray through the liquid (Snell's law at the wall or the free surface, out
// through the far wall or the floor), project where it leaves to the screen and read this
// picture there, so a full beaker is a cylinder lens that flips and magnifies the room behind
// it, attenuated by Beer–Lambert along the real path. Not used in a headset (one picture per
// eye would double the cost there) or in the loupe (its own camera): the shaders then fall
// back to blending (uBackdropOn = 0). Like three's own transmission, one liquid does not see
// another container through it. Units: drawing-buffer pixels.

import { HalfFloatType, LinearFilter, type Object3D, type Camera, type Scene, Vector2, type WebGLRenderer, WebGLRenderTarget, type Texture } from 'three';

/** the picture's size as a fraction of the drawing buffer */
const SCALE = 0.5;

export interface BackdropUniforms {
  uBackdrop: { value: Texture | null };
  uBackdropOn: { value: number };
  uBackdropSize: { value: Vector2 };
}

export class Backdrop {
  /** shared by every liquid material, so one capture serves them all */
  readonly uniforms: BackdropUniforms = { uBackdrop: { value: null }, uBackdropOn: { value: 0 }, uBackdropSize: { value: new Vector2(1, 1) } };
  /** what the picture leaves out: the liquid and the glass of every container */
  readonly hidden: Object3D[] = [];
  enabled = false;
  private target: WebGLRenderTarget | null = null;
  private readonly size = new Vector2();
  private readonly was: boolean[] = [];

  /** Draws the picture for this frame (or turns refraction off when it cannot be used). */
  capture(renderer: WebGLRenderer, scene: Scene, camera: Camera): void {
    const u = this.uniforms;
    if (!this.enabled || renderer.xr.isPresenting) {
      u.uBackdropOn.value = 0;
      return;
    }
    renderer.getDrawingBufferSize(this.size);
    const w = Math.max(1, Math.floor(this.size.x * SCALE));
    const h = Math.max(1, Math.floor(this.size.y * SCALE));
    if (!this.target || this.target.width !== w || this.target.height !== h) {
      this.target?.dispose();
      this.target = new WebGLRenderTarget(w, h, { type: HalfFloatType, minFilter: LinearFilter, magFilter: LinearFilter, depthBuffer: true });
    }
    const hidden = this.hidden;
    for (let i = 0; i < hidden.length; i++) {
      this.was[i] = hidden[i].visible;
      hidden[i].visible = false;
    }
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(before);
    for (let i = 0; i < hidden.length; i++) hidden[i].visible = this.was[i];
    u.uBackdrop.value = this.target.texture;
    u.uBackdropSize.value.copy(this.size);
    u.uBackdropOn.value = 1;
  }

  /** Refraction off until the next capture (before drawing with another camera). */
  off(): void {
    this.uniforms.uBackdropOn.value = 0;
  }

  dispose(): void {
    this.target?.dispose();
    this.target = null;
  }
}
