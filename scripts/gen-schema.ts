// Writes docs/experiment.schema.json from the zod schema (src/experiment/schema.ts), so that
// editors can complete and check experiment files. Run with `npm run schema`; the generated
// file is committed, and tests/experiment/schema.test.ts checks it is up to date.

import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { experimentJsonSchema } from '../src/experiment/json-schema';

const out = join(dirname(fileURLToPath(import.meta.url)), '..', 'docs', 'experiment.schema.json');
writeFileSync(out, `${JSON.stringify(experimentJsonSchema(), null, 2)}\n`);
console.log(`wrote ${out}`);
