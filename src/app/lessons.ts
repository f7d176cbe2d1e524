// The shipped lessons, bundled at build time (Vite's import.meta.glob over lessons/*.json: no
// fetch of arbitrary URLs). `?lesson=<id>` is looked up here, so only these ids can load.
// lessonBench() turns a lesson's apparatus into the app's BenchLayout: its glassware where the
// file puts it (the lesson's origin is the bench's), its dropper bottles in the back row, and
// the waste beaker beside them.

import { type Lesson, lessonExperiment, parseLessonValue } from '../lesson/index';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { CONTAINERS, dropperRow, PRESET_LABEL, ROD } from './layout';
import type { BenchLayout } from './labWorld';
import { PRESETS } from '../liquid/geometry/shape';

const files = import.meta.glob('../../lessons/*.json', { eager: true, import: 'default' }) as Record<string, unknown>;

let cache: Lesson[] | null = null;

/** Every shipped lesson, in file order. */
export function shippedLessons(): readonly Lesson[] {
  if (!cache) cache = Object.keys(files).sort().map((path) => parseLessonValue(files[path], path.replace(/^.*\//, '')));
  return cache;
}

/** The shipped lesson with this id, or null (anything else in the URL is ignored). */
export function findLesson(id: string | null): Lesson | null {
  if (!id) return null;
  return shippedLessons().find((l) => l.id === id) ?? null;
}

export function lessonBench(lesson: Lesson, unknowns: Readonly<Record<string, number>>): BenchLayout {
  const exp = lessonExperiment(lesson, unknowns, false);
  const containers: BenchLayout['containers'][number][] = exp.containers.map((c) => ({
    id: c.id,
    name: { key: 'glass.named', values: { kind: c.preset ? (PRESET_LABEL[c.preset] ?? 'glass.container') : 'glass.container', id: c.id } },
    shape: c.shape,
    position: c.pose.position.clone(),
    orientation: c.pose.quaternion.clone(),
    volume_m3: c.contents.volume,
    parts: c.contents.parts,
    color: c.contents.color,
    ...(c.shape.kind === 'test-tube' ? { gridN: 10 } : {}),
  }));
  const waste = CONTAINERS.find((c) => c.id === 'waste')!;
  if (!containers.some((c) => c.id === waste.id)) {
    containers.push({ id: waste.id, name: waste.name, shape: PRESETS[waste.preset](), position: new Vec3(...waste.position), orientation: new Quat(), volume_m3: 0, parts: [], color: null });
  }
  const droppers = exp.droppers.map((d, i) => ({ id: d.id, solution: d.solution, concM: d.concM, dropVolume: d.dropVolume, color: d.color, position: new Vec3(...dropperRow(i)) }));
  return { containers, droppers, rodId: exp.rods[0]?.id ?? ROD.id };
}
