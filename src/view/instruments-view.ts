// Drawing the bench's instruments (the model objects are src/lab/instruments): the pH
// meter's box with its display (pH to 0.01, the calibration points) and its probe — in the glass
// at the model's tip position, or lying in its holder in front of the box —, the probe thermometer's display,
// the pad of pH strips with the last strip dipped in its colour, and the printed universal
// indicator chart (pH 1–14) to compare it with. Read-only: the view never writes the model.
// Units: model metres (this group lives in LabView.lab, model coordinates).

import { BoxGeometry, CanvasTexture, CylinderGeometry, Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, type Object3D, PlaneGeometry, SRGBColorSpace } from 'three';
import { colourChart } from '../chem/index';
import { Vec3 } from '../liquid/math/vec3';

/** What the view reads of the model: the instruments and where a glass is. */
export interface InstrumentsSource {
  readonly instruments: {
    readonly meters: ReadonlyMap<string, { readonly in: string | null; readonly x: number; readonly h: number; readonly reading: number; readonly points: readonly unknown[] }>;
    readonly thermometers: ReadonlyMap<string, { readonly in: string | null; readonly x: number; readonly h: number; readonly reading: number }>;
    readonly strips: ReadonlyMap<string, { readonly color: string; readonly used: number }>;
  };
  /** a glass's local point (m) in model coordinates, into out; false for an unknown glass */
  glassPoint(id: string, local: Readonly<Vec3>, out: Vec3): boolean;
}

/** where the instruments stand: the front right of the bench, model m */
export const INSTRUMENTS_AT: readonly [number, number, number] = [0.22, 0, 0.2];
const PROBE_LENGTH = 0.14;

function display(w: number, h: number): { canvas: HTMLCanvasElement; ctx: CanvasRenderingContext2D; tex: CanvasTexture } {
  const canvas = document.createElement('canvas');
  canvas.width = w;
  canvas.height = h;
  const tex = new CanvasTexture(canvas);
  tex.colorSpace = SRGBColorSpace;
  return { canvas, ctx: canvas.getContext('2d')!, tex };
}

interface Probe {
  rod: Mesh;
  rest: Vec3;
}

/** What a click can take hold of: a probe (put into a glass, or back), a meter's box (calibrate), a pad of strips (dip one). */
export interface InstrumentTarget {
  readonly id: string;
  readonly kind: 'probe' | 'box' | 'pad';
  readonly object: Object3D;
}

export class InstrumentsView {
  readonly group = new Group();
  readonly targets: InstrumentTarget[] = [];
  private readonly screens = new Map<string, { ctx: CanvasRenderingContext2D; tex: CanvasTexture; shown: string }>();
  private readonly probes = new Map<string, Probe>();
  private readonly strips = new Map<string, { mat: MeshBasicMaterial; shown: string }>();
  private readonly _l = new Vec3();
  private readonly _p = new Vec3();

  constructor(private readonly src: InstrumentsSource) {
    const [x0, , z0] = INSTRUMENTS_AT;
    let x = x0;
    const body = new MeshLambertMaterial({ color: 0x3b4a5a });
    const probeMat = new MeshLambertMaterial({ color: 0xdde4ea });
    const addProbe = (id: string, at: number) => {
      const rod = new Mesh(new CylinderGeometry(0.006, 0.006, PROBE_LENGTH, 12), probeMat);
      rod.geometry.translate(0, PROBE_LENGTH / 2, 0);
      // at rest it lies along +x at the bench's front, in its holder (low: it hides no glass behind it)
      const rest = new Vec3(at - 0.07, 0.007, z0 + 0.06);
      rod.position.set(rest.x, rest.y, rest.z);
      this.group.add(rod);
      this.probes.set(id, { rod, rest });
      this.targets.push({ id, kind: 'probe', object: rod });
    };
    const addScreen = (id: string, at: number) => {
      const box = new Mesh(new BoxGeometry(0.09, 0.035, 0.07), body);
      box.position.set(at, 0.0175, z0);
      const d = display(256, 128);
      const screen = new Mesh(new PlaneGeometry(0.07, 0.035), new MeshBasicMaterial({ map: d.tex }));
      screen.position.set(at, 0.036, z0 + 0.005);
      screen.rotation.x = -Math.PI / 2.6;
      this.group.add(box, screen);
      this.screens.set(id, { ctx: d.ctx, tex: d.tex, shown: '' });
      this.targets.push({ id, kind: 'box', object: box }, { id, kind: 'box', object: screen });
    };
    for (const id of src.instruments.meters.keys()) {
      addScreen(id, x);
      addProbe(id, x);
      x -= 0.13;
    }
    for (const id of src.instruments.thermometers.keys()) {
      addScreen(id, x);
      addProbe(id, x);
      x -= 0.13;
    }
    for (const id of src.instruments.strips.keys()) {
      const pad = new Mesh(new BoxGeometry(0.05, 0.01, 0.02), new MeshLambertMaterial({ color: 0xe9d9a8 }));
      pad.position.set(x, 0.005, z0 + 0.02);
      const mat = new MeshBasicMaterial({ color: 0xf4e3b0 });
      const strip = new Mesh(new PlaneGeometry(0.008, 0.06), mat);
      strip.rotation.x = -Math.PI / 2;
      strip.position.set(x, 0.011, z0 - 0.02);
      this.group.add(pad, strip);
      this.targets.push({ id, kind: 'pad', object: pad });
      this.strips.set(id, { mat, shown: '' });
      this.group.add(this.chart(x - 0.1, z0));
      x -= 0.2;
    }
    this.sync();
  }

  /** The printed colour chart: 14 swatches with their pH under them. */
  private chart(x: number, z: number): Mesh {
    const d = display(512, 96);
    const chart = colourChart();
    const w = 512 / chart.length;
    d.ctx.fillStyle = '#ffffff';
    d.ctx.fillRect(0, 0, 512, 96);
    d.ctx.font = 'bold 22px sans-serif';
    d.ctx.textAlign = 'center';
    chart.forEach((e, i) => {
      d.ctx.fillStyle = e.color;
      d.ctx.fillRect(i * w + 2, 6, w - 4, 52);
      d.ctx.fillStyle = '#111111';
      d.ctx.fillText(String(e.pH), i * w + w / 2, 86);
    });
    d.tex.needsUpdate = true;
    const m = new Mesh(new PlaneGeometry(0.16, 0.03), new MeshBasicMaterial({ map: d.tex }));
    m.rotation.x = -Math.PI / 2;
    m.position.set(x, 0.002, z);
    return m;
  }

  /** Copies the model's readings and probe positions in (redraws a display only when its text changes). */
  sync(): void {
    const inst = this.src.instruments;
    for (const [id, m] of inst.meters) this.screen(id, `pH ${m.reading.toFixed(2)}`, m.points.length ? `CAL ${m.points.length}` : '');
    for (const [id, t] of inst.thermometers) this.screen(id, `${t.reading.toFixed(1)} °C`, '');
    for (const [id, p] of [...inst.meters, ...inst.thermometers]) {
      const probe = this.probes.get(id);
      if (!probe) continue;
      if (p.in !== null && this.src.glassPoint(p.in, this._l.set(p.x, p.h, 0), this._p)) {
        probe.rod.position.set(this._p.x, this._p.y, this._p.z);
        probe.rod.rotation.z = 0;
      } else {
        probe.rod.position.set(probe.rest.x, probe.rest.y, probe.rest.z);
        probe.rod.rotation.z = -Math.PI / 2;
      }
    }
    for (const [id, s] of inst.strips) {
      const v = this.strips.get(id);
      if (v && v.shown !== s.color) {
        v.mat.color.set(s.color);
        v.shown = s.color;
      }
    }
  }

  private screen(id: string, text: string, sub: string): void {
    const s = this.screens.get(id);
    const key = `${text}|${sub}`;
    if (!s || s.shown === key) return;
    s.shown = key;
    const c = s.ctx;
    c.fillStyle = '#c9d8b6';
    c.fillRect(0, 0, 256, 128);
    c.fillStyle = '#111111';
    c.font = 'bold 52px monospace';
    c.textAlign = 'center';
    c.fillText(text, 128, 66);
    c.font = '26px monospace';
    c.fillText(sub, 128, 108);
    s.tex.needsUpdate = true;
  }
}
