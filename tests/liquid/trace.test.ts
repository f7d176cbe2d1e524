// `meniscus run FILE --trace OUT.ndjson --trace-hz N` writes one JSON line per sample
// with each container's volume, level, tilt, surface rms, heights, vortex, mixedness and the
// totals; its last line agrees with the report; no progress bar when stderr is not a terminal.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';

describe('meniscus run --trace', () => {
  it('samples at N Hz from t = 0 to the end, each line a whole JSON object; the last agrees with the report', () => {
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-trace-'));
    const file = join(dir, 'exp.json');
    writeFileSync(
      file,
      JSON.stringify({
        title: 'trace',
        until_s: 3,
        containers: [
          { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 150, color: '#3a7bd5' } },
          { id: 'B', preset: 'beaker-250', position_mm: [140, 0, 0] },
        ],
        actions: [{ at_s: 0.2, pour: { from: 'A', into: 'B', tilt_deg: 80, for_s: 1 } }],
      }),
    );
    const trace = join(dir, 'out.ndjson');
    let stdout = '';
    let stderr = '';
    const rc = main(['run', file, '--json', '--trace', trace, '--trace-hz', '10'], (s) => (stdout += s), (s) => (stderr += s));
    expect(rc).toBe(0);
    const lines = readFileSync(trace, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    expect(lines.length).toBe(31);
    lines.forEach((l, i) => {
      expect(l.time_s).toBeCloseTo(i / 10, 9);
    });
    const last = lines[lines.length - 1];
    const report = JSON.parse(stdout);
    for (const id of ['A', 'B']) {
      const c = last.containers[id];
      expect(c.volume_mL).toBeCloseTo(report.containers[id].volume_mL, 5);
      expect(c.heights_mm.rim).toHaveLength(4);
      for (const k of ['level_mm', 'tilt_deg', 'surface_rms_mm', 'mixedness', 'head_mm']) expect(Number.isFinite(c[k])).toBe(true);
      expect(c.vortex).toHaveProperty('dip_mm');
    }
    expect(last.totals.spilled_mL).toBeCloseTo(report.totals.spilled_mL, 5);
    // during the pour A loses liquid and B gains it: a time series from one run
    const firstIn = lines.findIndex((l) => l.containers.B.volume_mL > 0);
    expect(firstIn).toBeGreaterThan(0);
    expect(last.containers.B.volume_mL).toBeGreaterThan(10);
    expect(lines[firstIn].containers.A.volume_mL).toBeLessThan(150);
    expect(stderr).toBe('');
  });

  it('refuses a bad --trace-hz with exit code 2', () => {
    let stderr = '';
    expect(main(['run', 'examples/pour-coloured-water.json', '--trace', join(tmpdir(), 'x.ndjson'), '--trace-hz', '0'], () => {}, (s) => (stderr += s))).toBe(2);
    expect(stderr).toMatch(/--trace-hz/);
  });
});
