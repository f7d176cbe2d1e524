// One container on screen: the glass, the liquid body (the cavity lathe clipped by the free-
// surface plane in its fragment shader) and the surface grid, in one group that follows the
// container's pose. sync() reads the model; it allocates nothing.

import { EMPTY_GLASS_M3 } from '../liquid/thresholds';
import { type BufferGeometry, Color, CylinderGeometry, Group, Mesh, MeshLambertMaterial, type ShaderMaterial, Vector3, type Vector4 } from 'three';
import { dyeToLinear } from '../liquid/dye';
import { cavityGeometry, glassGeometry, sampledRadii } from './glass-geometry';
import { LiquidColours } from './liquid-colours';
import type { Backdrop } from './backdrop';
import { glassMaterial } from './glass-material';
import { liquidBodyMaterial, trackModelMatrix } from './materials';
import type { ChemistryView, ContainerView } from './model-types';
import { PROFILE_SAMPLES, SurfaceMesh } from './surface-mesh';

/** Less than this is drawn as an empty glass, m³ (0.05 mL). */

const _rgb: number[] = new Array(16).fill(0);
const _up = new Vector3();

/**
 * The path the displayed colour is the transmittance through, m: the chemistry solves each
 * glass's colour through its width (src/lab/container-chemistry.ts), so the shaders' Beer–Lambert
 * takes that as the reference and a path L gives colour^(L / ref).
 */
export function colourReferencePath(radii: ArrayLike<number>): number {
  let r = 0;
  for (let i = 0; i < radii.length; i++) r = Math.max(r, radii[i]);
  return Math.min(0.12, Math.max(0.005, 2 * r));
}

/** settled precipitate layer drawn at the bottom, m */
const SEDIMENT_H = 0.0025;
/** the shortest time between two reads of one glass's colour lattices, ms (15 a second: a
 * spreading colour still moves smoothly, and a read costs 0.5–2 ms of JS in a big beaker) */
const COLOUR_REFRESH_MS = 66;

export class ContainerMesh {
  readonly group = new Group();
  readonly glass: Mesh<BufferGeometry, ShaderMaterial>;
  private readonly body: Mesh<BufferGeometry, ShaderMaterial>;
  private readonly surface: SurfaceMesh;
  private readonly colour = new Color();
  private readonly colours: LiquidColours | null;
  private coloursReadAt = Number.NEGATIVE_INFINITY;
  private readonly sediment: Mesh<CylinderGeometry, MeshLambertMaterial>;
  private readonly refPath: number;

  constructor(
    readonly container: ContainerView,
    private readonly chemistry: ChemistryView | null = null,
    /** linear RGB of each solid phase (3 per solid, the chemistry's solid order), for the settled layer */
    private readonly solidColours: Float32Array | null = null,
    /** the refraction picture (left out of it: this glass and its liquid) */
    backdrop: Backdrop | null = null,
  ) {
    const shape = container.shape;
    this.glass = new Mesh(glassGeometry(shape), glassMaterial(shape.profile.height + shape.wall, shape.wall, backdrop?.uniforms));
    this.glass.renderOrder = 3;
    const radii = sampledRadii(shape, PROFILE_SAMPLES);
    this.refPath = colourReferencePath(radii);
    this.body = new Mesh(cavityGeometry(shape), liquidBodyMaterial(shape.wall, radii, shape.profile.height, this.refPath, backdrop?.uniforms));
    this.body.renderOrder = 1;
    trackModelMatrix(this.body);
    trackModelMatrix(this.glass);
    this.surface = new SurfaceMesh(shape, container.surface, backdrop?.uniforms);
    backdrop?.hidden.push(this.glass, this.body, this.surface.mesh);
    const r0 = Math.max(0.002, shape.profile.radiusAt(SEDIMENT_H) * 0.97);
    this.sediment = new Mesh(new CylinderGeometry(r0, r0, SEDIMENT_H, 24), new MeshLambertMaterial({ transparent: true, opacity: 0 }));
    this.sediment.position.y = shape.wall + SEDIMENT_H / 2;
    this.sediment.renderOrder = 0;
    this.sediment.visible = false;
    this.group.add(this.sediment, this.body, this.surface.mesh, this.glass);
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
    const has = c.volume > EMPTY_GLASS_M3;
    this.body.visible = has;
    this.surface.mesh.visible = has;
    if (!has) {
      this.sediment.visible = false;
      return;
    }
    if (c.mixing?.meanDisplayColour) {
      c.mixing.meanDisplayColour(_rgb); // the model's colourer (dye, or chemistry)
      this.colour.setRGB(_rgb[0], _rgb[1], _rgb[2]);
    } else {
      c.concentration(_rgb);
      // the model carries dye optical densities; the eye sees their transmittance
      this.colour.setRGB(dyeToLinear(_rgb[0]), dyeToLinear(_rgb[1]), dyeToLinear(_rgb[2]));
    }
    const turbid = this.chemistry ? Math.min(1, Math.max(0, this.chemistry.bulkColour(_rgb))) : 0;
    this.syncSediment();
    _up.set(c.up.x, c.up.y, c.up.z);
    const u = this.body.material.uniforms;
    (u.uColour.value as Color).copy(this.colour);
    (u.uUp.value as Vector3).copy(_up);
    u.uPlane.value = c.planeOffset;
    u.uTurbid.value = turbid;
    this.surface.setColour(this.colour, this.refPath, turbid);
    this.surface.sync(c.surface, _up, c.planeOffset);
  }

  /** The settled share of the precipitate as a darker layer on the floor of the glass. */
  private syncSediment(): void {
    const sed = this.chemistry?.sediment;
    const sc = this.solidColours;
    let settled = 0;
    let all = 0;
    let r = 0;
    let g = 0;
    let b = 0;
    if (sed) {
      for (let i = 0; i < sed.settled_mol.length; i++) {
        const n = sed.settled_mol[i];
        settled += n;
        all += n + sed.suspended_mol[i];
        if (sc && n > 0) {
          r += n * sc[3 * i];
          g += n * sc[3 * i + 1];
          b += n * sc[3 * i + 2];
        }
      }
    }
    const show = settled > 1e-9 && all > 0;
    this.sediment.visible = show;
    if (!show) return;
    const m = this.sediment.material;
    m.opacity = Math.min(0.95, 0.25 + 0.7 * (settled / all));
    // the solid's own colour (mole-weighted), a little shaded; the liquid's without a table
    if (sc) m.color.setRGB(r / settled, g / settled, b / settled).multiplyScalar(0.8);
    else m.color.copy(this.colour).multiplyScalar(0.72);
  }

  /** Re-reads every colour cell now if the lattices or the colourer changed, and maps the
   * plane texture onto the glass (a new glass: its textures were filled when they were made). */
  refreshColours(): void {
    if (!this.colours || this.container.volume <= EMPTY_GLASS_M3) return;
    this.colours.update();
    this.setPlaneMap();
  }

  /** Whether a pass over this glass's colour cells is under way (readColours goes on with it). */
  get readingColours(): boolean {
    return this.colours?.reading ?? false;
  }

  /**
   * Reads up to `budget` of this glass's colour cells (LiquidColours.read): a pass under way goes
   * on; a new one begins only if the lattices or the colourer changed and COLOUR_REFRESH_MS of
   * `now` (performance.now(), ms) have passed since the last one began. Returns the cells read.
   */
  readColours(now: number, budget: number): number {
    const cs = this.colours;
    if (!cs || this.container.volume <= EMPTY_GLASS_M3) return 0;
    const going = cs.reading;
    if (!going && now - this.coloursReadAt < COLOUR_REFRESH_MS) return 0;
    const n = cs.read(budget);
    if (n > 0 && !going) this.coloursReadAt = now;
    if (n > 0 && !cs.reading) this.setPlaneMap();
    return n;
  }

  private setPlaneMap(): void {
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
    this.sediment.geometry.dispose();
    this.sediment.material.dispose();
    this.colours?.dispose();
  }
}
