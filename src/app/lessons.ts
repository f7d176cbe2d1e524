// The shipped lessons, bundled at build time (Vite's import.meta.glob over lessons/*.json: no
// fetch of arbitrary URLs). `?lesson=<id>` is looked up here, so only these ids can load.
// Their benches are laid out by src/lesson/lesson-bench.ts.

import { type Lesson, parseLessonValue } from '../lesson/index';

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
