// One container on screen: the glass, the liquid body (the cavity lathe clipped by the free-
// surface plane in its fragment shader) and the surface grid, in one group that follows the
// container's pose. sync() reads the model; it allocates nothing.

import { type BufferGeometry, Color, Group, Mesh, type ShaderMaterial, Vector3, type Vector4 } from 'three';
import { dyeToLinear } from '../liquid/dye';
import { cavityGeometry, glassGeometry } from './glassGeometry';
import { LiquidColours } from './LiquidColours';
import { glassMaterial, liquidBodyMaterial } from './materials';
import type { ContainerView } from './modelTypes';
import { SurfaceMesh } from './SurfaceMesh';

/** Less than this is drawn as an empty glass, m³ (0.05 mL). */
const EMPTY = 5e-8;

const _rgb: number[] = new Array(16).fill(0);
const _up = new Vector3();

/** Clear water is mostly see-through; a strongly absorbing solution is nearly opaque. */
export function liquidOpacity(t: Readonly<Color>): number {
  return Math.min(0.94, 0.3 + 0.75 * (1 - Math.min(t.r, t.g, t.b)));
}

export class ContainerMesh {
  readonly group = new Group();
  readonly glass: Mesh<BufferGeometry, ShaderMaterial>;
  private readonly body: Mesh<BufferGeometry, ShaderMaterial>;
  private readonly surface: SurfaceMesh;
  private readonly colour = new Color();
  private readonly colours: LiquidColours | null;

  constructor(readonly container: ContainerView) {
    const shape = container.shape;
    this.glass = new Mesh(glassGeometry(shape), glassMaterial());
    this.glass.renderOrder = 3;
    this.body = new Mesh(cavityGeometry(shape), liquidBodyMaterial(shape.wall));
    this.body.renderOrder = 1;
    this.surface = new SurfaceMesh(shape, container.surface);
    this.group.add(this.body, this.surface.mesh, this.glass);
    this.group.name = container.id;
    this.glass.userData.pickId = container.id;
    this.colours = container.mixing ? new LiquidColours(container.mixing) : null;
    if (this.colours) {
      this.surface.useLattice(this.colours.surfaceTex);
      const u = this.body.material.uniforms;
      u.uPlaneTex.value = this.colours.planeTex;
      u.uUsePlane.value = 1;
    }
    this.sync();
  }

  sync(): void {
    const c = this.container;
    this.group.position.set(c.position.x, c.position.y, c.position.z);
    this.group.quaternion.set(c.orientation.x, c.orientation.y, c.orientation.z, c.orientation.w);
    const has = c.volume > EMPTY;
    this.body.visible = has;
    this.surface.mesh.visible = has;
    if (!has) return;
    if (c.mixing?.meanDisplayColour) {
      c.mixing.meanDisplayColour(_rgb); // the model's colourer (dye, or chemistry)
      this.colour.setRGB(_rgb[0], _rgb[1], _rgb[2]);
    } else {
      c.concentration(_rgb);
      // the model carries dye optical densities; the eye sees their transmittance
      this.colour.setRGB(dyeToLinear(_rgb[0]), dyeToLinear(_rgb[1]), dyeToLinear(_rgb[2]));
    }
    const opacity = liquidOpacity(this.colour);
    _up.set(c.up.x, c.up.y, c.up.z);
    const u = this.body.material.uniforms;
    (u.uColour.value as Color).copy(this.colour);
    (u.uUp.value as Vector3).copy(_up);
    u.uPlane.value = c.planeOffset;
    u.uOpacity.value = opacity;
    this.surface.setColour(this.colour, opacity);
    this.surface.sync(c.surface, _up, c.planeOffset);
  }

  /** Re-read the colour lattices (callers spread this over frames: colours change slowly). */
  refreshColours(): void {
    if (!this.colours || this.container.volume <= EMPTY) return;
    this.colours.update();
    const pl = this.container.mixing!.plane;
    (this.body.material.uniforms.uPlaneMap.value as Vector4).set(pl.radius, pl.rowHeight, pl.maxRows, pl.rows);
  }

  setHighlight(on: boolean): void {
    this.glass.material.uniforms.uHighlight.value = on ? 1 : 0;
  }

  dispose(): void {
    this.glass.geometry.dispose();
    this.glass.material.dispose();
    this.body.geometry.dispose();
    this.body.material.dispose();
    this.surface.dispose();
    this.colours?.dispose();
  }
}
