// The meniscus CLI: reports, exit codes, and errors that name the file and the field.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';

function runMain(args: string[]) {
  let out = '';
  let err = '';
  const code = main(args, (s) => (out += s), (s) => (err += s));
  return { code, out, err };
}

const dir = mkdtempSync(join(tmpdir(), 'meniscus-cli-'));
function file(name: string, body: unknown): string {
  const p = join(dir, name);
  writeFileSync(p, typeof body === 'string' ? body : JSON.stringify(body));
  return p;
}

describe('meniscus run', () => {
  it('prints one JSON report with the documented fields, and the pour moved liquid', () => {
    const r = runMain(['run', 'examples/pour-coloured-water.json', '--json', '--until', '8']);
    expect(r.code).toBe(0);
    const rep = JSON.parse(r.out);
    for (const k of ['time_s', 'steps', 'containers', 'totals', 'diagnostics']) expect(rep).toHaveProperty(k);
    for (const k of ['volume_mL', 'level_mm', 'capacity_mL', 'tilt_deg', 'surface_rms_mm', 'color']) expect(rep.containers.B).toHaveProperty(k);
    for (const k of ['initial_mL', 'in_containers_mL', 'in_flight_mL', 'spilled_mL', 'drift_mL']) expect(rep.totals).toHaveProperty(k);
    for (const k of ['nan_count', 'max_substeps', 'step_ms_median', 'step_ms_p99']) expect(rep.diagnostics).toHaveProperty(k);
    expect(rep.time_s).toBeCloseTo(8, 6);
    expect(rep.containers.B.volume_mL).toBeGreaterThan(120);
    expect(rep.containers.B.color).toBe('#3a7bd5');
    expect(Math.abs(rep.totals.drift_mL)).toBeLessThan(1e-9 * rep.totals.initial_mL);
    expect(rep.diagnostics.nan_count).toBe(0);
  });

  it('exits 2 with the file name and the field path on an invalid file', () => {
    const p = file('bad-tilt.json', {
      title: 't',
      containers: [{ id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0] }],
      actions: [{ at_s: 1, tilt: { container: 'A', tilt_deg: 400, over_s: 1 } }],
    });
    const r = runMain(['run', p]);
    expect(r.code).toBe(2);
    expect(r.err).toContain('bad-tilt.json');
    expect(r.err).toMatch(/actions\[0\]\.tilt\.tilt_deg/);
  });

  it('exits 2 on malformed JSON, a missing file and bad arguments', () => {
    expect(runMain(['run', file('broken.json', '{"title": ')]).code).toBe(2);
    expect(runMain(['run', join(dir, 'nope.json')]).code).toBe(2);
    const bad = runMain(['run', 'examples/pour-coloured-water.json', '--dt', 'fast']);
    expect(bad.code).toBe(2);
    expect(bad.err).toContain('--dt');
    expect(runMain(['fly']).code).toBe(2);
  });

  it('the installed bin runs and sets the exit code', () => {
    const ok = execFileSync('node', ['bin/meniscus.mjs', 'run', 'examples/pour-coloured-water.json', '--json', '--until', '1'], { encoding: 'utf8' });
    expect(JSON.parse(ok).steps).toBe(120);
    const bad = spawnSync('node', ['bin/meniscus.mjs', 'run', file('t.json', { title: 1 })], { encoding: 'utf8' });
    expect(bad.status).toBe(2);
    expect(bad.stderr).toContain('title');
  });
});
