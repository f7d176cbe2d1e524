// Resources: the memory an experiment file costs is bounded per byte of input. The
// probe parses (and compiles) the worst inputs of each kind at the 2 MiB size limit in a child
// Node whose heap is capped at 96 MiB: baseline (~9 MiB) + the text + 40 bytes per input byte.
// It must finish; then the heap in use after a parse (garbage included) is under 32 B/byte and
// what a parsed and compiled file keeps is under 8 B/byte (docs/hardening.md has the figures).
import { spawnSync } from 'node:child_process';
import { expect, it } from 'vitest';

it('parsing any input at the size limit fits a 96 MiB heap; under 32 B in use and 8 B kept per input byte', () => {
  const r = spawnSync(process.execPath, ['--expose-gc', '--max-old-space-size=96', '--import', 'tsx', 'tests/experiment/memory-probe.ts'], { encoding: 'utf8', timeout: 240_000 });
  expect(r.status, r.stderr.slice(-2000)).toBe(0);
  const rows = r.stdout
    .trim()
    .split('\n')
    .map((l) => JSON.parse(l))
    .filter((x) => 'name' in x);
  expect(rows.length).toBe(6);
  for (const row of rows) {
    expect(row.bytes, row.name).toBeGreaterThan(2_000_000);
    expect(row.inUsePerByte, row.name).toBeLessThan(32);
    expect(row.retainedPerByte, row.name).toBeLessThan(8);
  }
  expect(rows.find((x) => x.name.startsWith('valid')).ok).toBe(true);
}, 250_000);
