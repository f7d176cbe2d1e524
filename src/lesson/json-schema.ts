// The JSON Schema of a lesson file, generated from the zod schema (zod 4's z.toJSONSchema),
// for editors' completion and checking. Cross-reference checks (ids, species, unknowns) are
// not in it; parseLesson still applies them.

import { z } from 'zod';
import { LessonFile } from './schema';

export function lessonJsonSchema(): Record<string, unknown> {
  const s = z.toJSONSchema(LessonFile, { unrepresentable: 'any' }) as Record<string, unknown>;
  return {
    ...s,
    $id: 'https://meniscus.example/lesson.schema.json',
    title: 'Meniscus lesson',
    description: 'A Meniscus lesson: an experiment bench (apparatus), steps with completion checks, questions, a score, hidden unknowns and a play-through script; texts in ja and en. See docs/lessons.md.',
  };
}
