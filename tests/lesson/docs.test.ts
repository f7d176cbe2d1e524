// docs/lessons.md names every field of the lesson format, and every check kind.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { LessonFile } from '../../src/lesson/index';

const doc = readFileSync(join(import.meta.dirname, '../../docs/lessons.md'), 'utf8');

describe('docs/lessons.md', () => {
  it('documents every top-level field and every check', () => {
    const fields = Object.keys(LessonFile.shape);
    const checks = ['volume', 'added', 'species', 'solid', 'pH', 'stirred', 'mixed', 'spilled', 'drops', 'all', 'any'];
    const more = ['instructions', 'hints', 'check', 'points', 'prompt', 'answer', 'tolerance', 'units', 'choices', 'max_attempts', 'pass_at', 'hint_penalty', 'sets', 'decimals', 'actions', 'answers', 'until_s'];
    const missing = [...fields, ...checks, ...more].filter((f) => !doc.includes(`\`${f}\``) && !doc.includes(`"${f}"`));
    expect(missing).toEqual([]);
  });
});

describe('docs/lesson.schema.json', () => {
  it('is up to date with the zod schema (npx tsx scripts/gen-lesson-schema.ts)', async () => {
    const { lessonJsonSchema } = await import('../../src/lesson/index');
    const onDisk = JSON.parse(readFileSync(join(import.meta.dirname, '../../docs/lesson.schema.json'), 'utf8'));
    expect(onDisk).toEqual(JSON.parse(JSON.stringify(lessonJsonSchema())));
  });
});
