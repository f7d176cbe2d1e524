// A panel in the VR scene drawn into a CanvasTexture on a plane, with buttons a controller ray
// can point at: the common part of the lesson board (lesson-board.ts) and the VR preferences
// (button-board.ts). Subclasses draw into `canvas` and list their buttons' pixel boxes in
// `boxes`; hit() maps a ray to an enabled button's id through the plane's uv, buttonPoint()
// gives a button's scene point (m). The app decides what the buttons do.

import { CanvasTexture, DoubleSide, Mesh, MeshBasicMaterial, PlaneGeometry, Raycaster, SRGBColorSpace, type Vector3 } from 'three';

export interface BoardBox {
  id: string;
  x0: number;
  x1: number;
  y0: number;
  y1: number;
  enabled: boolean;
}

export abstract class CanvasBoard {
  readonly mesh: Mesh<PlaneGeometry, MeshBasicMaterial>;
  protected readonly canvas = document.createElement('canvas');
  protected readonly texture: CanvasTexture;
  private readonly raycaster = new Raycaster();
  /** the buttons drawn last, in canvas pixels */
  protected boxes: BoardBox[] = [];

  constructor(
    name: string,
    width_m: number,
    /** canvas size, px */
    protected readonly W: number,
    protected readonly H: number,
    /** false: drawn as is, not through the renderer's tone mapping */
    toneMapped = true,
  ) {
    this.canvas.width = W;
    this.canvas.height = H;
    this.texture = new CanvasTexture(this.canvas);
    this.texture.colorSpace = SRGBColorSpace;
    this.mesh = new Mesh(new PlaneGeometry(width_m, (width_m * H) / W), new MeshBasicMaterial({ map: this.texture, side: DoubleSide, toneMapped }));
    this.mesh.name = name;
    this.mesh.userData.rayTarget = true; // the VR ray's reticle lands on it
  }

  /** The id of the enabled button the ray from `origin` along `dir` hits, or null. */
  hit(origin: Vector3, dir: Vector3): string | null {
    if (!this.mesh.visible) return null;
    this.raycaster.set(origin, dir);
    const h = this.raycaster.intersectObject(this.mesh, false)[0];
    if (!h?.uv) return null;
    const x = h.uv.x * this.W;
    const y = (1 - h.uv.y) * this.H;
    return this.boxes.find((b) => b.enabled && x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1)?.id ?? null;
  }

  /** A button's centre in scene coordinates (m), or null when it is not drawn. */
  buttonPoint(id: string, out: Vector3): Vector3 | null {
    const b = this.boxes.find((x) => x.id === id);
    if (!b) return null;
    const g = this.mesh.geometry.parameters;
    this.mesh.updateWorldMatrix(true, false);
    return out.set(((b.x0 + b.x1) / 2 / this.W - 0.5) * g.width, (0.5 - (b.y0 + b.y1) / 2 / this.H) * g.height, 0).applyMatrix4(this.mesh.matrixWorld);
  }

  dispose(): void {
    this.texture.dispose();
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}
