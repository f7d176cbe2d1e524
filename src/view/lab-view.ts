// The scene: renderer, camera, lights, and the lab group (model coordinates, offset so that
// the bench top stands at bench height). Holds a ContainerMesh per container and an Object3D
// per prop; sync() copies the model's state in, render() draws. No model writes here.

import {
  type Texture,
  NeutralToneMapping,
  PMREMGenerator,
  AmbientLight,
  Color,
  DirectionalLight,
  Group,
  HemisphereLight,
  Mesh,
  MeshLambertMaterial,
  type Object3D,
  PerspectiveCamera,
  PlaneGeometry,
  Raycaster,
  Scene,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { BENCH, SINK } from '../lab/layout';
import { ContactShadow } from './contact-shadows';
import { Backdrop } from './backdrop';
import { ContainerMesh } from './container-mesh';
import { AutoQuality, type QualityLevel, SETTINGS } from './quality';
import { labRoom } from './room';
import { InstancedParticles } from './instanced-particles';
import type { ChemistryView, ContainerView, ParticlesView } from './model-types';
import { Landing } from './landing';
import { Splashes } from './splashes';
import { StreamMesh } from './stream-mesh';
import { type PuddleColours, type PuddleView, WetPatches } from './wet-patches';
import { FilmMesh, type FilmView } from './film-mesh';
import { Loupe } from './loupe';
import type { StopcockMesh, StopcockView } from './instruments';
import { VolumetricDecor } from './volumetric-view';

export interface LabViewOptions {
  canvasParent: HTMLElement;
  labOffset: { x: number; y: number; z: number };
  particleCapacity: number;
  /** the bench top and the sink (model x/z, m): where spills leave wet patches, and where they drain */
  bench?: { minX: number; maxX: number; minZ: number; maxZ: number };
  sink?: { minX: number; maxX: number; minZ: number; maxZ: number; top: number };
  /** 'points' (default: the swept stream, one instanced draw) or 'instanced' (the old InstancedMesh dots, for comparison) */
  particleRenderer?: 'points' | 'instanced';
  /** the learner's quality preference, followed live ('auto': the frame time chooses); none: 'auto' */
  quality?: QualitySource;
}

/** The quality preference as the view sees it: the value now and each change (the app's preferences store fits). */
export interface QualitySource {
  get(): { readonly quality: 'auto' | QualityLevel };
  subscribe(fn: (now: { readonly quality: 'auto' | QualityLevel }, before: { readonly quality: 'auto' | QualityLevel }) => void): unknown;
}

const _v = new Vector3();
const _size = new Vector2();
/** colour cells the view reads per second of frame time (about 1 µs each: ≈ 0.4 ms of JS in a
 * 90 Hz frame), and the most and fewest in one frame */
const COLOUR_CELLS_PER_S = 36_000;
const COLOUR_CELLS_MIN = 300;
const COLOUR_CELLS_MAX = 4_000;

export class LabView {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(55, 1, 0.02, 30);
  /** the camera and the XR controllers' spaces: turned, recentred and raised in VR (src/input/XRComfort) */
  readonly rig = new Group();
  /** model coordinates live in here */
  readonly lab = new Group();
  readonly containers = new Map<string, ContainerMesh>();
  readonly props = new Map<string, Object3D>();
  /** the particles in flight as a stream (StreamMesh), with their splashes and the wet bench */
  readonly particles: StreamMesh;
  readonly splashes = new Splashes();
  readonly wet: WetPatches | null;
  /** the liquid on the outside of each glass, by container id */
  readonly films = new Map<string, FilmMesh>();
  /** the inner-wall films above the liquid */
  readonly innerFilms = new Map<string, FilmMesh>();
  private readonly containerViews: ContainerView[] = [];
  private readonly shadows: ContactShadow[] = [];
  /** the frames' time summed, ms (the colour reads' clock) */
  private colourClock = 0;
  /** the room, with and without its small things (low quality shows the plain one) */
  private readonly room = labRoom(true);
  private readonly roomPlain = labRoom(false);
  private envTexture: Texture | null = null;
  private envPending = false;
  private frames = 0;
  private readonly auto = new AutoQuality();
  /** the quality level in effect, and whether it follows the frame time */
  quality: QualityLevel = 'high';
  qualityAuto = true;
  private readonly hemi: HemisphereLight;
  private readonly instanced: InstancedParticles | null = null;
  private readonly raycaster = new Raycaster();
  private readonly pickables: Object3D[] = [];
  private highlighted: string | null = null;
  private colourTurn = 0;
  /** the containers' meshes in the order they were added (the colour round-robin) */
  private readonly containerMeshes: ContainerMesh[] = [];
  /** the glass whose colour pass is under way, if any */
  private colourBusy: ContainerMesh | null = null;
  /** volumetric glassware's scales, menisci and stopcocks, and the desktop loupe */
  readonly volumetric = new Map<string, VolumetricDecor>();
  readonly loupe: Loupe;
  /** the scene behind the liquid, for refraction (high quality, on a screen) */
  readonly backdrop = new Backdrop();

  constructor(opts: LabViewOptions) {
    this.renderer = new WebGLRenderer({ antialias: false, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.xr.enabled = true;
    this.renderer.xr.setReferenceSpaceType('local-floor');
    opts.canvasParent.appendChild(this.renderer.domElement);
    this.renderer.toneMapping = NeutralToneMapping;
    this.scene.background = new Color(0x8fa3b0);
    this.hemi = new HemisphereLight(0xeef4ff, 0x554433, 1.6);
    this.scene.add(this.hemi, new AmbientLight(0xffffff, 0.4));
    this.scene.add(this.room, this.roomPlain);
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.6, 2.5, 1.2);
    this.scene.add(sun);
    const floor = new Mesh(new PlaneGeometry(8, 8), new MeshLambertMaterial({ color: 0x5d646a }));
    floor.rotation.x = -Math.PI / 2;
    this.scene.add(floor);
    this.lab.position.set(opts.labOffset.x, opts.labOffset.y, opts.labOffset.z);
    this.scene.add(this.lab);
    const b = opts.bench ?? BENCH;
    const sink = opts.sink ?? { minX: SINK.min[0], maxX: SINK.max[0], minZ: SINK.min[2], maxZ: SINK.max[2], top: SINK.max[1] };
    this.wet = b ? new WetPatches(b.minX, b.maxX, b.minZ, b.maxZ) : null;
    if (this.wet) this.lab.add(this.wet.mesh);
    const landing = new Landing(this.containerViews, this.splashes, sink);
    this.particles = new StreamMesh(opts.particleCapacity, 64, landing);
    this.lab.add(this.particles.mesh, this.splashes.points);
    if (opts.particleRenderer === 'instanced') {
      this.instanced = new InstancedParticles(opts.particleCapacity);
      this.particles.mesh.visible = false;
      this.lab.add(this.instanced.mesh);
    }
    // the camera rides in the XR rig (identity on the desktop; XRComfort places it in VR)
    this.rig.name = 'xr-rig';
    this.rig.add(this.camera);
    this.scene.add(this.rig);
    this.loupe = new Loupe(this);
    const prefs = opts.quality;
    this.followPreference(prefs?.get().quality ?? 'auto');
    prefs?.subscribe((p, before) => {
      if (p.quality !== before.quality) this.followPreference(p.quality);
    });
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  /** 'auto' lets the frame time choose; a level fixes it. */
  private followPreference(q: 'auto' | QualityLevel): void {
    this.qualityAuto = q === 'auto';
    this.auto.reset('high');
    this.setQuality(q === 'auto' ? 'high' : q);
  }

  /** Applies a quality level (src/view/quality.ts). */
  setQuality(level: QualityLevel): void {
    this.quality = level;
    const s = SETTINGS[level];
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, s.maxPixelRatio));
    if (!this.renderer.xr.isPresenting) this.renderer.xr.setFramebufferScaleFactor(s.xrFramebufferScale);
    this.room.visible = s.roomDetail;
    this.roomPlain.visible = !s.roomDetail;
    this.splashes.points.visible = s.splashes;
    for (const sh of this.shadows) sh.mesh.visible = s.contactShadows;
    this.backdrop.enabled = s.refraction;
    this.scene.environment = s.environment ? this.envTexture : null;
    this.scene.environmentIntensity = 0.3;
    // with the IBL lighting the room, the hemisphere light steps back
    this.hemi.intensity = s.environment && this.envTexture ? 0.9 : 1.4;
  }

  /** The RoomEnvironment IBL, made once after the first frame (its module is loaded then too). */
  private async makeEnvironment(): Promise<void> {
    this.envPending = true;
    const { RoomEnvironment } = await import('three/examples/jsm/environments/RoomEnvironment.js');
    const pmrem = new PMREMGenerator(this.renderer);
    const room = new RoomEnvironment();
    this.envTexture = pmrem.fromScene(room, 0.04).texture;
    room.dispose();
    pmrem.dispose();
    this.setQuality(this.quality);
    this.warmShaders(); // the lit materials now take the environment map: new programs
  }

  /**
   * Compiles the program of every material in the scene, hidden objects' too: the stream, the
   * splashes, the films, the wet patches and the sediment appear only once liquid moves, and
   * linking their shaders then stalled the first pour for about 0.3 s (seen in a CPU profile).
   * Once compiled, each program's first-use checks run too (below).
   * The objects are shown only for the synchronous part of compileAsync (it gathers the
   * materials before it returns), so no frame draws them.
   */
  private warmShaders(): void {
    const hidden: Object3D[] = [];
    this.scene.traverse((o) => {
      if (o.visible) return;
      hidden.push(o);
      o.visible = true;
    });
    let ready: Promise<unknown>;
    try {
      ready = this.renderer.compileAsync(this.scene, this.camera);
    } finally {
      for (const o of hidden) o.visible = false;
    }
    // three checks a program and reads its uniforms on its first draw, which waits on the GPU
    // process for the link (that was the stall): do it now, while nothing is pouring
    void ready.then(() => {
      for (const p of this.renderer.info.programs ?? []) {
        p.getUniforms();
        p.getAttributes();
      }
    });
  }

  addContainer(c: ContainerView, chemistry: ChemistryView | null = null, solidColours: Float32Array | null = null): ContainerMesh {
    const m = new ContainerMesh(c, chemistry, solidColours, this.backdrop);
    this.containers.set(c.id, m);
    this.containerMeshes.push(m);
    this.containerViews.push(c);
    const sh = new ContactShadow(c);
    sh.mesh.visible = SETTINGS[this.quality].contactShadows;
    this.shadows.push(sh);
    this.lab.add(sh.mesh);
    m.refreshColours();
    this.lab.add(m.group);
    this.pickables.push(m.glass);
    if (VolumetricDecor.wanted(c)) {
      this.volumetric.set(c.id, new VolumetricDecor(c, m.group));
      if (c.shape.scale) this.loupe.targets.push(m.glass);
    }
    return m;
  }

  /**
   * Reads colour cells this frame, within a budget of COLOUR_CELLS_PER_S × dt: a glass's pass
   * under way goes on first, then the next glasses round-robin that changed and were not begun in
   * the last 66 ms (ContainerMesh.readColours). So a frame at 90 Hz reads about 400 cells (a big
   * beaker in five frames), a slow frame a whole glass, and a still bench none.
   */
  private readColours(now: number, dt: number): void {
    let budget = Math.min(COLOUR_CELLS_MAX, Math.max(COLOUR_CELLS_MIN, COLOUR_CELLS_PER_S * dt));
    const busy = this.colourBusy;
    if (busy) {
      budget -= busy.readColours(now, budget);
      if (!busy.readingColours) this.colourBusy = null;
      if (budget <= 0) return;
    }
    const all = this.containerMeshes;
    const n = all.length;
    for (let k = 0; k < n && budget > 0; k++) {
      const i = (this.colourTurn + 1 + k) % n;
      const m = all[i];
      if (m === busy) continue;
      const read = m.readColours(now, budget);
      if (read === 0) continue;
      budget -= read;
      this.colourTurn = i;
      if (m.readingColours) {
        this.colourBusy = m;
        return;
      }
    }
  }

  /** Draws the film on the outside of glass `id` and its hanging drops, in the glass's group. */
  addFilm(id: string, film: FilmView, side: 'outer' | 'inner' = 'outer'): FilmMesh | null {
    const m = this.containers.get(id);
    if (!m) return null;
    const f = new FilmMesh(film, m.container.shape.wall, side);
    m.group.add(f.group);
    (side === 'inner' ? this.innerFilms : this.films).set(id, f);
    return f;
  }

  /** Draws the model's puddle on the bench, in its cells' colours. */
  attachPuddle(puddle: PuddleView, colours: PuddleColours | null): void {
    this.wet?.attach(puddle, colours);
  }

  /** Draws a burette's stopcock; returns its mesh, whose handle the desktop control picks. */
  addStopcock(view: StopcockView): StopcockMesh | null {
    return this.volumetric.get(view.id)?.addStopcock(view) ?? null;
  }

  /** A prop whose meshes carry userData.pickId = id can be picked. */
  addProp(id: string, obj: Object3D, pickable: boolean): void {
    this.props.set(id, obj);
    this.lab.add(obj);
    if (pickable) obj.traverse((o) => o.userData.pickId && this.pickables.push(o));
  }

  addStatic(obj: Object3D): void {
    this.lab.add(obj);
  }

  /** The id of the nearest pickable under normalised device coordinates, or null. */
  pick(ndcX: number, ndcY: number): string | null {
    this.raycaster.setFromCamera(_size.set(ndcX, ndcY), this.camera);
    const hits = this.raycaster.intersectObjects(this.pickables, false);
    for (const h of hits) {
      const id = h.object.userData.pickId as string | undefined;
      if (id && h.object.visible) return id;
    }
    return null;
  }

  /** The ray under the pointer, in model coordinates. */
  rayModel(ndcX: number, ndcY: number, origin: Vector3, dir: Vector3): void {
    this.raycaster.setFromCamera(_size.set(ndcX, ndcY), this.camera);
    origin.copy(this.raycaster.ray.origin).sub(this.lab.position);
    dir.copy(this.raycaster.ray.direction);
  }

  get domElement(): HTMLCanvasElement {
    return this.renderer.domElement;
  }

  setHighlight(id: string | null): void {
    if (id === this.highlighted) return;
    if (this.highlighted) this.containers.get(this.highlighted)?.setHighlight(false);
    this.highlighted = id;
    if (id) this.containers.get(id)?.setHighlight(true);
  }

  /** Follows the model: `dt` is the frame's time, s (the lab's frame clock). */
  sync(particles: ParticlesView, dt: number): void {
    for (const m of this.containers.values()) m.sync();
    for (const d of this.volumetric.values()) d.sync();
    this.colourClock += dt * 1000;
    this.readColours(this.colourClock, dt);
    this.renderer.getDrawingBufferSize(_size);
    if (this.instanced) this.instanced.sync(particles);
    else this.particles.sync(particles, dt);
    this.splashes.update(dt, _size.y);
    this.wet?.update(dt);
    for (const f of this.films.values()) f.update();
    for (const f of this.innerFilms.values()) f.update();
    if (!this.instanced) this.particles.mesh.visible = this.particles.drawn > 0;
    if (SETTINGS[this.quality].contactShadows) for (const sh of this.shadows) sh.sync();
    if (++this.frames === 2) this.warmShaders();
    if (this.frames > 1 && !this.envPending && SETTINGS[this.quality].environment) void this.makeEnvironment();
    if (this.qualityAuto) {
      const budget = this.renderer.xr.isPresenting ? 1000 / 72 : 1000 / 60;
      const next = this.auto.push(dt * 1000, budget);
      if (next) this.setQuality(next);
    }
  }

  render(): void {
    this.backdrop.capture(this.renderer, this.scene, this.camera);
    this.renderer.render(this.scene, this.camera);
    this.backdrop.off();
    this.loupe.render();
  }

  /** Client-pixel position of a model-space point (for HUD anchors and the test hook). */
  toClient(x: number, y: number, z: number): { x: number; y: number } {
    _v.set(x, y, z).add(this.lab.position).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((_v.x + 1) / 2) * r.width, y: r.top + ((1 - _v.y) / 2) * r.height };
  }

  resize(): void {
    const w = window.innerWidth;
    const h = window.innerHeight;
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
    if (!this.renderer.xr.isPresenting) this.renderer.setSize(w, h);
  }
}
