// The desktop loupe: hovering a graduated glass shows a magnified view of the scale
// and the meniscus under the pointer, in a square beside it, rendered from the main camera's own
// position (so the parallax of the learner's eye height is kept) with a field LOUPE_FIELD wide at
// the glass: 16 mm across 240 px, so a burette's 0.1 mL marks (0.96 mm) are 14 px apart and
// ±0.02 mL is ±3 px. Off in VR, where bringing the eyes close is the loupe. View only.

import { type Object3D, PerspectiveCamera, Raycaster, type Scene, Vector2, Vector3, type WebGLRenderer } from 'three';

/** How wide the loupe's field is at the glass under the pointer, m. */
export const LOUPE_FIELD = 0.016;
/** The loupe's size on screen, CSS px. */
export const LOUPE_SIZE_PX = 240;

export interface LoupeHost {
  readonly renderer: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
}

export class Loupe {
  private readonly cam = new PerspectiveCamera(10, 1, 0.005, 20);
  private readonly ray = new Raycaster();
  private readonly ndc = new Vector2();
  /** the world point looked at, when the pointer is over a graduated glass */
  readonly target = new Vector3();
  active = false;
  private px = 0;
  private py = 0;
  /** the graduated glasses' meshes the pointer may hover */
  readonly targets: Object3D[] = [];

  constructor(private readonly host: LoupeHost) {
    const el = host.renderer.domElement;
    el.addEventListener('pointermove', (e) => this.hover(e.clientX, e.clientY));
    el.addEventListener('pointerleave', () => {
      this.active = false;
    });
  }

  /** Looks under a client-pixel point for a graduated glass (also the test hook's way in). */
  hover(clientX: number, clientY: number): boolean {
    const r = this.host.renderer.domElement.getBoundingClientRect();
    this.px = clientX - r.left;
    this.py = clientY - r.top;
    this.ndc.set((this.px / Math.max(1, r.width)) * 2 - 1, 1 - (this.py / Math.max(1, r.height)) * 2);
    this.ray.setFromCamera(this.ndc, this.host.camera);
    const hit = this.ray.intersectObjects(this.targets, false)[0];
    this.active = !!hit;
    if (hit) this.target.copy(hit.point);
    return this.active;
  }

  /** Draws the loupe over the frame just rendered (call after the main render). */
  render(): void {
    const { renderer, scene, camera } = this.host;
    if (!this.active || renderer.xr.isPresenting) return;
    const r = renderer.domElement.getBoundingClientRect();
    const s = LOUPE_SIZE_PX;
    // to the left of the pointer (the lesson panel is on the right), level with it, kept on screen
    const x = Math.min(Math.max(3, this.px - s - 32), r.width - s - 3);
    const yTop = Math.min(Math.max(3, this.py - s / 2), r.height - s - 3);
    const y = r.height - yTop - s; // the viewport counts from the bottom
    camera.getWorldPosition(this.cam.position);
    const d = Math.max(0.05, this.cam.position.distanceTo(this.target));
    this.cam.fov = (2 * Math.atan(LOUPE_FIELD / 2 / d) * 180) / Math.PI;
    this.cam.aspect = 1;
    this.cam.near = Math.max(0.005, camera.near);
    this.cam.updateProjectionMatrix();
    this.cam.lookAt(this.target);
    const autoClear = renderer.autoClear;
    renderer.setScissorTest(true);
    // a dark frame, then the magnified view inside it
    renderer.setScissor(x - 3, y - 3, s + 6, s + 6);
    renderer.setViewport(x - 3, y - 3, s + 6, s + 6);
    renderer.setClearColor(0x202428, 1);
    renderer.clear();
    renderer.setScissor(x, y, s, s);
    renderer.setViewport(x, y, s, s);
    renderer.autoClear = true;
    renderer.render(scene, this.cam);
    renderer.autoClear = autoClear;
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, r.width, r.height);
  }
}
