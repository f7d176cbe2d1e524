import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { type Lesson, parseLesson } from '../../src/lesson/index';

export const LESSON_DIR = join(import.meta.dirname, '../../lessons');
export const LESSON_FILES = readdirSync(LESSON_DIR).filter((f) => f.endsWith('.json')).sort();

export function loadLesson(file: string): Lesson {
  return parseLesson(readFileSync(join(LESSON_DIR, file), 'utf8'), `lessons/${file}`);
}
