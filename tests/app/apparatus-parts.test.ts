// The kinds of apparatus above the model come through one registry per layer: a view part, an
// input part and a description part per kind, composed by src/app/apparatus-parts.ts (which the
// Lab uses as it is). The stopwatch fixture (tests/fixtures/apparatus/stopwatch/) is added with
// a model registry line, a view line and a description line only, and is drawn (a dial and a
// hand per watch, the hand at the angle its lab time gives, counted here step by step), synced
// from the one loop and described (its label and the summary's end). The default kinds' parts
// are built the same way: the burette's stopcock is drawn once, and turned through the XR tools
// and the keyboard hooks the input registry merges, and said in its label; an ice cube is drawn
// at the size the model has left of it and made a grabbable; a kind's line for a kind the bench
// lacks is skipped.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { Group, type Mesh, type Object3D } from 'three';
import { describe, expect, it } from 'vitest';
import { ApparatusParts, DEFAULT_REGISTRIES } from '../../src/app/apparatus-parts';
import { createI18n } from '../../src/i18n/index';
import { DEFAULT_INPUTS } from '../../src/input/apparatus/registry';
import type { ApparatusInputContext } from '../../src/input/apparatus/kind';
import { DEFAULT_KINDS } from '../../src/lab/apparatus/registry';
import { LabModel, type LabModelSpec } from '../../src/lab/lab-model';
import { PRESETS } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { DEFAULT_DESCRIPTIONS } from '../../src/ui/apparatus/registry';
import type { ApparatusScene } from '../../src/view/apparatus/kind';
import { DEFAULT_VIEWS } from '../../src/view/apparatus/registry';
import { stopwatchDescription } from '../fixtures/apparatus/stopwatch/describe';
import { stopwatches } from '../fixtures/apparatus/stopwatch/index';
import { SWEEP_S, stopwatchView } from '../fixtures/apparatus/stopwatch/view';

const spec = (): LabModelSpec => ({
  bench: 'timing',
  containers: [
    { id: 'beaker', shape: PRESETS['beaker-250'](), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 50e-6, parts: [{ solution: 'water', concM: null, volume: 50e-6 }], color: null },
    { id: 'burette', shape: PRESETS['burette-50'](), position: new Vec3(0.2, 0.2, 0), orientation: new Quat(), volume_m3: 40e-6, parts: [{ solution: 'NaOH', concM: 0.1, volume: 40e-6 }], color: null },
  ],
  droppers: [],
  rods: [],
  faucet: { position: new Vec3(-0.3, 0.35, 0.2), flow: 0 },
  water: true,
  particleCapacity: 4000,
});

const i18n = createI18n('en');
const t = i18n.t;

/** A scene without a renderer: what the view parts add, and the stopcocks they ask for. */
function scene() {
  const root = new Group();
  const stopcocks: string[] = [];
  const s: ApparatusScene = {
    addStatic: (o) => void root.add(o),
    addProp: (_id, o) => void root.add(o),
    addStopcock: (b) => {
      stopcocks.push(b.id);
      const group = new Group();
      root.add(group);
      return { group } as unknown as ReturnType<ApparatusScene['addStopcock']>;
    },
    containers: new Map<string, { group: Object3D }>(),
  };
  return { root, stopcocks, s };
}

/** The input parts' context; the canvas is a bare event target (the stopcock's control listens on it). */
function inputs(model: LabModel): ApparatusInputContext {
  return {
    model,
    dom: new EventTarget() as HTMLElement,
    camera: null as unknown as ApparatusInputContext['camera'],
    glassAt: () => null,
    bufferOf: () => null,
    addGrabbable: () => {
      throw new Error('no kind on this bench has a grabbable of its own');
    },
    addButton: () => {
      throw new Error('no kind on this bench has a HUD button');
    },
    t,
  };
}

const withStopwatch = {
  views: [...DEFAULT_VIEWS, stopwatchView],
  inputs: DEFAULT_INPUTS,
  descriptions: [...DEFAULT_DESCRIPTIONS, stopwatchDescription],
};

describe('the kinds of apparatus through the view, input and description registries', () => {
  it('draws, syncs and describes a kind added from a fixture folder and one line per layer', () => {
    const model = new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [stopwatches(['watch', 'lap']), ['after-world']]] });
    const { root, s } = scene();
    const parts = new ApparatusParts(model, s, inputs(model), { model, t, nameOf: (id) => id }, withStopwatch);
    const drawn = root.getObjectByName('stopwatches')!;
    expect(drawn.children.map((c) => c.name)).toEqual(['watch-dial', 'lap-dial']);
    const hand = root.getObjectByName('watch-hand') as Mesh;
    const lap = root.getObjectByName('lap-hand') as Mesh;
    expect(hand.rotation.z).toBe(0);

    expect(model.apply({ op: 'stopwatch', watch: 'watch', action: 'start' })).toBe(true);
    const steps = 90;
    for (let i = 0; i < steps; i++) model.step();
    // not drawn until the frame's sync
    expect(hand.rotation.z).toBe(0);
    parts.sync({ labDt: steps / 120, time: model.time });
    // 90 steps of 1/120 s = 0.75 s: 0.75/60 of a turn, clockwise
    expect(hand.rotation.z).toBeCloseTo((-2 * Math.PI * 0.75) / SWEEP_S, 12);
    expect(Math.abs(lap.rotation.z)).toBe(0);

    const r = model.report();
    expect(parts.state('watch', r)).toEqual(['running, 0.75 s']);
    expect(parts.state('beaker', r)).toEqual([]);
    // the tap's sentence first (its line comes first), then the watches'
    expect(parts.summary(r)).toEqual(['The tap is off.', 'Stopwatch watch: running, 0.75 s. Stopwatch lap: stopped at 0.00 s.']);
    model.setTap(true);
    model.apply({ op: 'stopwatch', watch: 'watch', action: 'stop' });
    for (let i = 0; i < 30; i++) model.step();
    parts.sync({ labDt: 30 / 120, time: model.time });
    expect(hand.rotation.z).toBeCloseTo((-2 * Math.PI * 0.75) / SWEEP_S, 12);
    expect(parts.summary(model.report())[0]).toBe('The tap is running.');
    expect(parts.state('watch', model.report())).toEqual(['stopped at 0.75 s']);
  });

  it('builds the default kinds the same way: the stopcock drawn, turned by XR and keys, said; lines without a kind skipped', () => {
    const model = new LabModel(spec());
    const { root, stopcocks, s } = scene();
    // the stopwatch's lines, on a bench without stopwatches: skipped, nothing drawn, nothing said
    const parts = new ApparatusParts(model, s, inputs(model), { model, t, nameOf: (id) => id }, withStopwatch);
    expect(root.getObjectByName('stopwatches')).toBeUndefined();
    expect(stopcocks).toEqual(['burette']);
    const xr = parts.xrTools();
    expect(xr.stopcocks.map((c) => c.id)).toEqual(['burette']);
    expect(xr.stopcocks[0].handle.parent).toBe(root);
    expect(xr.openOf('burette')).toBe(0);
    xr.setOpen('burette', 0.4);
    expect(model.burettes.get('burette')!.open).toBe(0.4);
    expect(parts.state('burette', null)).toEqual(['stopcock 40 % open']);
    const keys = parts.keys({ say: () => undefined, t, nameOf: (id) => id, isGlass: (id) => model.world.hasContainer(id), colourWords: () => '', settled: () => Promise.resolve() });
    keys.keyboard.setStopcock?.('burette', 0);
    expect(keys.keyboard.stopcockOf?.('burette')).toEqual({ open: 0, drops: 0 });
    expect(parts.state('burette', null)).toEqual(['stopcock closed']);
    expect(parts.saysWhatIsUnder('burette')).toBe(true);
    expect(parts.saysWhatIsUnder('beaker')).toBe(false);
    // no pipette, no flask to invert: the tools have nothing to work
    expect(xr.pipetteOf('beaker')).toBeNull();
    expect(xr.invert('beaker')).toBe(false);
    expect(parts.summary(model.report())).toEqual(['The tap is off.']);
    expect(DEFAULT_REGISTRIES.views).toBe(DEFAULT_VIEWS);
  });

  it('draws each solid as a prop that shrinks as it melts, and makes it a grabbable under its label', () => {
    const sp = spec();
    const model = new LabModel({ ...sp, containers: [sp.containers[0]], solids: [{ id: 'ice', kind: 'ice', size: 0.012, position: new Vec3(0, 0.03, 0) }] });
    const { root, s } = scene();
    const grabbed: { id: string; kind: string; key: string }[] = [];
    const ctx = { ...inputs(model), addGrabbable: (g: { id: string; kind: string }, label: { key: string }) => void grabbed.push({ id: g.id, kind: g.kind, key: label.key }) };
    const parts = new ApparatusParts(model, s, ctx, { model, t, nameOf: (id) => id });
    expect(grabbed).toEqual([{ id: 'ice', kind: 'solid', key: 'glass.ice' }]);
    const prop = root.children.find((o) => o.userData.size0 !== undefined)!;
    expect(prop.scale.x).toBe(1);
    for (let i = 0; i < 600; i++) model.step();
    parts.sync({ labDt: 5, time: model.time });
    const body = model.world.solids.bodies[0];
    // 5 s in water at 25 °C melts some of it: the prop is drawn at the size the model has left
    expect(body.size).toBeLessThan(0.012);
    expect(prop.scale.x).toBeCloseTo(body.size / 0.012, 12);
    expect(prop.scale.x).toBeLessThan(1);
    expect(parts.state('ice', model.report())[0]).toMatch(/^(floating in|in) beaker/);
  });

  it('the Lab holds no kind-specific view, control or description code; it composes through ApparatusParts', () => {
    const lab = readFileSync(join(import.meta.dirname, '..', '..', 'src', 'app', 'lab.ts'), 'utf8');
    const access = readFileSync(join(import.meta.dirname, '..', '..', 'src', 'app', 'access.ts'), 'utf8');
    expect(lab).toContain('new ApparatusParts(');
    for (const name of ['InversionView', 'BubblesView', 'InstrumentsView', 'HeaterView', 'hotplateMesh', 'StopcockControl', 'InstrumentControl', 'HOTPLATE_STEPS', 'setStopcock', 'setSuction'])
      expect(lab, name).not.toContain(name);
    for (const name of ['InstrumentKeys', 'solidState', 'stopcockOpenState', 'standsIn', 'tapOn', 'setStopcock', 'setSuction']) expect(access, name).not.toContain(name);
  });
});
