// Writes docs/lesson.schema.json from the zod schema (src/lesson/schema.ts). Run with
// `npx tsx scripts/gen-lesson-schema.ts`; tests/lesson/docs.test.ts checks it is up to date.
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { lessonJsonSchema } from '../src/lesson/json-schema';

const out = join(dirname(fileURLToPath(import.meta.url)), '..', 'docs', 'lesson.schema.json');
writeFileSync(out, `${JSON.stringify(lessonJsonSchema(), null, 2)}\n`);
console.log(`wrote ${out}`);
