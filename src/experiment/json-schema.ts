// The JSON Schema of the experiment file, generated from the zod schema (zod 4's
// z.toJSONSchema). Checks that zod runs in code (refinements, cross-references) are not in
// it; the loader still applies them.

import { z } from 'zod';
import { ExperimentFile } from './schema';

export function experimentJsonSchema(): Record<string, unknown> {
  const s = z.toJSONSchema(ExperimentFile, { unrepresentable: 'any' }) as Record<string, unknown>;
  return {
    ...s,
    $id: 'https://meniscus.example/experiment.schema.json',
    title: 'Meniscus experiment',
    description: 'A Meniscus experiment file: glassware, contents and a timed script of actions. Lengths in mm, volumes in mL, angles in degrees, times in seconds. See docs/experiment-format.md.',
  };
}
