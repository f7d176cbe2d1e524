// The malformed-lesson corpus: every file is rejected quickly,
// with a `file: path: message` line naming the field, every line clean.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { LessonError, parseLesson } from '../../src/lesson/index';

const dir = join(import.meta.dirname, '../fixtures/bad-lessons');
const expected: Record<string, { path: string; message: string }> = JSON.parse(readFileSync(join(dir, '../bad-lessons.expected.json'), 'utf8'));
const files = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();

describe('malformed lessons', () => {
  it('has a corpus of at least 20 files, each with an expectation', () => {
    expect(files.length).toBeGreaterThanOrEqual(20);
    expect(Object.keys(expected).sort()).toEqual(files);
  });

  for (const f of files) {
    it(`rejects ${f}`, () => {
      const text = readFileSync(join(dir, f), 'utf8');
      const t0 = performance.now();
      let err: unknown;
      try {
        parseLesson(text, f);
      } catch (e) {
        err = e;
      }
      expect(performance.now() - t0).toBeLessThan(1000);
      expect(err).toBeInstanceOf(LessonError);
      const e = err as LessonError;
      const want = expected[f];
      const line = e.message.split('\n').find((l) => l.startsWith(`${f}: ${want.path}: `));
      expect(line, `no line for ${want.path} in:\n${e.message}`).toBeDefined();
      expect(line).toContain(want.message);
      // one clean line per error: no control, bidi or escape character from the file
      for (const l of e.message.split('\n')) {
        expect(l.startsWith(`${f}: `), l).toBe(true);
        expect(l, JSON.stringify(l)).not.toMatch(/[\p{Cc}\p{Cf}\u2028\u2029]/u);
      }
    });
  }
});
