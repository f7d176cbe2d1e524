import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { STOCKROOM } from '../../src/chem/data/stockroom';
import { ACTION_KINDS, DEFAULT_KNOWN_SOLUTIONS, experimentJsonSchema } from '../../src/experiment';

describe('the JSON Schema in docs/', () => {
  it('is up to date with the zod schema (run `npm run schema`)', () => {
    const onDisk = JSON.parse(readFileSync('docs/experiment.schema.json', 'utf8'));
    expect(onDisk).toEqual(JSON.parse(JSON.stringify(experimentJsonSchema())));
  });

  it('lists every action kind and rejects unknown keys', () => {
    const s = experimentJsonSchema() as { properties: Record<string, { items?: { properties: Record<string, unknown>; additionalProperties: boolean } }> };
    const action = s.properties.actions.items!;
    for (const k of ACTION_KINDS) expect(action.properties).toHaveProperty(k);
    expect(action.additionalProperties).toBe(false);
  });
});

describe('the default stockroom ids', () => {
  it('are all in the chemistry stockroom', () => {
    const ids = new Set(STOCKROOM.map((s) => s.id));
    for (const id of DEFAULT_KNOWN_SOLUTIONS) expect(ids.has(id), id).toBe(true);
  });
});

describe('the format document', () => {
  it('mentions every field of the schema', () => {
    const doc = readFileSync('docs/experiment-format.md', 'utf8');
    const names = new Set<string>();
    const walk = (v: unknown) => {
      if (Array.isArray(v)) v.forEach(walk);
      else if (v && typeof v === 'object') {
        const o = v as Record<string, unknown>;
        if (o.properties && typeof o.properties === 'object') for (const k of Object.keys(o.properties)) names.add(k);
        Object.values(o).forEach(walk);
      }
    };
    walk(experimentJsonSchema());
    for (const n of names) expect(doc, n).toContain(`\`${n}\``);
  });
});
