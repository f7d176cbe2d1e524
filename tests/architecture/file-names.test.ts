// One file-naming convention across src and tests: kebab-case (lower-case words joined by
// hyphens, digits allowed), so a module's path can be guessed from what it models.
import { readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = join(import.meta.dirname, '..', '..');
const KEBAB = /^[a-z0-9]+(-[a-z0-9]+)*$/;

function entries(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    return e.isDirectory() ? [p, ...entries(p)] : [p];
  });
}

/** The name before its first dot (`a-b.property.test.ts` → `a-b`). */
function stem(path: string): string {
  return path.split(/[\\/]/).pop()!.split('.')[0];
}

function offenders(dirs: string[]): string[] {
  return dirs.flatMap((d) => entries(join(ROOT, d))).filter((p) => !KEBAB.test(stem(p))).map((p) => relative(ROOT, p));
}

describe('file names', () => {
  it('every file and folder in src and tests is kebab-case', () => {
    expect(offenders(['src', 'tests'])).toEqual([]);
  });

  it('the check sees a PascalCase, a camelCase and a snake_case name', () => {
    for (const bad of ['LabModel.ts', 'labApp.ts', 'lab_app.test.ts']) expect(KEBAB.test(stem(bad))).toBe(false);
    for (const good of ['lab-model.ts', 'cmi5-link.ts', 'a11y.test.mjs', 'vite-env.d.ts']) expect(KEBAB.test(stem(good))).toBe(true);
  });
});
