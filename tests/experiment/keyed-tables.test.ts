// Ids that are names every JavaScript object has ("silent data loss"): the schema
// refuses each of them in every place an id is taken, with a clear message, and every table in
// src keyed by an id is a Map or a null-prototype object, so even an id that got past the
// schema could not vanish from a report or read Object.prototype.
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment';
import { RESERVED_IDS } from '../../src/experiment/limits';
import { readFileSync } from 'node:fs';
import { LessonPlayer, lessonExperiment, parseLesson } from '../../src/lesson';
import { LabTracker } from '../../src/lesson/lab-tracker';
import { drawUnknowns } from '../../src/lesson/unknowns';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { worldReport } from '../../src/liquid/report';
import { LiquidWorld } from '../../src/liquid/world';

const file = (id: string, where: 'container' | 'dropper' | 'rod' | 'into' | 'stir-rod' | 'solution') => ({
  containers: [
    { id: where === 'container' ? id : 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: where === 'solution' ? { solution: id, volume_mL: 10 } : { volume_mL: 100, color: '#112233' } },
    { id: 'B', preset: 'beaker-250', position_mm: [150, 0, 0] },
  ],
  droppers: [{ id: where === 'dropper' ? id : 'd', solution: 'NaOH' }],
  rods: [{ id: where === 'rod' ? id : 'rod' }],
  actions: [
    { pour: { from: 'A', into: where === 'into' ? id : 'B', tilt_deg: 100, for_s: 1 } },
    { stir: { in: 'B', turns_per_s: 1, direction: 'cw', radius_mm: 5, for_s: 1, rod: where === 'stir-rod' ? id : 'rod' } },
  ],
});

/** the name, held in a variable so that no property access spells it */
const PROTO = ['__', 'proto', '__'].join('');
const CTOR = 'constructor';

const PATHS = {
  container: 'containers[0].id',
  dropper: 'droppers[0].id',
  rod: 'rods[0].id',
  into: 'actions[0].pour.into',
  'stir-rod': 'actions[1].stir.rod',
  solution: 'containers[0].contents.solution',
} as const;

describe('reserved ids', () => {
  it('the list has the prototype names, and the base file is valid', () => {
    for (const k of Object.getOwnPropertyNames(Object.prototype)) expect(RESERVED_IDS.has(k), k).toBe(true);
    expect(() => parseExperimentValue(file('ok', 'into'), 'ok.json')).toThrow('unknown container "ok"');
    expect(parseExperimentValue(file('d2', 'dropper'), 'ok.json').droppers[0].id).toBe('d2');
  });

  for (const id of RESERVED_IDS) {
    for (const [where, path] of Object.entries(PATHS)) {
      it(`${JSON.stringify(id)} as a ${where} id is refused at ${path}`, () => {
        expect(() => parseExperimentValue(file(id, where as keyof typeof PATHS), 'x.json')).toThrow(
          `x.json: ${path}: ${JSON.stringify(id)} is a name every JavaScript object already has; choose another`,
        );
      });
    }
  }
});

describe('every table keyed by an id', () => {
  it('the world report (containers by id) keeps a container named __proto__ or constructor', () => {
    const w = new LiquidWorld();
    for (const [i, id] of ['__proto__', 'constructor', 'toString'].entries()) {
      w.addContainer({ id, shape: preset('beaker-100'), position: new Vec3(i * 0.2, 0, 0), orientation: new Quat(), volume_m3: (i + 1) * 10e-6 });
    }
    const r = worldReport(w);
    expect(Object.keys(r.containers).sort()).toEqual(['__proto__', 'constructor', 'toString']);
    expect(r.containers[PROTO].volume_mL).toBeCloseTo(10, 9);
    const byId = r.containers as Record<string, { volume_mL: number } | undefined>;
    expect(byId[CTOR]?.volume_mL).toBeCloseTo(20, 9);
    expect(JSON.parse(JSON.stringify(r)).containers.toString.volume_mL).toBeCloseTo(30, 9);
  });

  it("a lesson's unknowns (values by id) never read Object.prototype", () => {
    const u = { min: 0.1, max: 0.2, units: 'mol/L', sets: { container: 'A' } };
    const v = drawUnknowns([{ ...u, id: '__proto__' }, { ...u, id: 'valueOf' }], 'seed', 'lesson');
    expect(Object.keys(v).sort()).toEqual(['__proto__', 'valueOf']);
    for (const x of Object.values(v)) expect(x).toBeGreaterThanOrEqual(0.1);
    expect((drawUnknowns([], 's', 'l') as Record<string, number | undefined>)[CTOR]).toBeUndefined();
  });

  it('the lab tracker (drops, added, removed, stirred by id) counts __proto__ and hasOwnProperty', () => {
    const t = new LabTracker();
    t.drop(0, '__proto__', 0.05);
    t.drop(0, '__proto__', 0.05);
    const c = (v: number) => ({ volume_mL: v, vortex: { omega: 5 } });
    t.sample({ time_s: 0, containers: { hasOwnProperty: c(10) } } as never);
    t.sample({ time_s: 1, containers: { hasOwnProperty: c(12) } } as never);
    const e = t.events;
    expect(Object.keys(e.drops)).toEqual(['__proto__']);
    expect(e.drops[PROTO]).toBe(2);
    const added = e.added_mL as Record<string, number | undefined>;
    const stirred = e.stirred_s as Record<string, number | undefined>;
    const removed = e.removed_mL as Record<string, number | undefined>;
    expect(added.hasOwnProperty).toBeCloseTo(2, 9);
    expect(stirred.hasOwnProperty).toBeCloseTo(1, 9);
    expect(removed[CTOR]).toBeUndefined();
  });

  it("the lesson player (hints by step or question id, answers by question id) keeps a step named __proto__ and a question named constructor", () => {
    const base = parseLesson(readFileSync('lessons/02-titration.json', 'utf8'), '02.json');
    const lesson = {
      ...base,
      steps: [{ ...base.steps[0], id: PROTO }, ...base.steps.slice(1)],
      questions: base.questions.map((q) => (q.kind === 'choice' ? { ...q, id: CTOR } : q)),
    };
    const p = new LessonPlayer(lesson);
    expect(p.showHint()).toBeTruthy();
    expect(p.hintsShown(PROTO)).toHaveLength(1);
    const choice = base.questions.find((q) => q.kind === 'choice');
    expect(p.answer(CTOR, choice?.kind === 'choice' ? choice.answer : '')).toBe(true);
    expect(p.answer(CTOR, 'wrong')).toBe(true); // settled: a second answer does not count
    const snap = p.snapshot();
    expect(Object.keys(snap.hints)).toEqual([PROTO]);
    expect(Object.keys(snap.answers)).toEqual([CTOR]);
  });

  it("a lesson's bench with an unknown named __proto__ and no value for it keeps the file's concentration", () => {
    const base = parseLesson(readFileSync('lessons/02-titration.json', 'utf8'), '02.json');
    const unknowns = base.unknowns.map((u) => ({ ...u, id: PROTO }));
    const lesson = { ...base, unknowns, data: { ...base.data, unknowns } };
    const exp = lessonExperiment(lesson, {}, false);
    const set = unknowns[0].sets as { container: string };
    const c = exp.containers.find((x) => x.id === set.container);
    const fileConc = base.data.apparatus.containers.find((x) => x.id === set.container)?.contents?.conc_M ?? null;
    expect(c?.contents.parts[0].concM).toBe(fileConc);
    // a computed key makes an own property, as drawUnknowns' null-prototype table holds it
    const table: Record<string, number> = { [PROTO]: 0.123 };
    expect(lessonExperiment(lesson, table, false).containers.find((x) => x.id === set.container)?.contents.parts[0].concM).toBe(0.123);
  });
});
