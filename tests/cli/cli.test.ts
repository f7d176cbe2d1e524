// The meniscus CLI: reports, exit codes, and errors that name the file and the field.
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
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

  it('says in words what the solids did: the marble chip that reacted is the CO₂ the acid freed (CaCO₃ 100.09 g/mol, 24.465 L/mol at 25 °C)', () => {
    const r = runMain(['run', 'examples/marble-and-zinc.json', '--until', '10']);
    expect(r.code).toBe(0);
    const reacted = Number(/chip +marble in acid-marble, [\d.]+ g, ([\d.]+) mg reacted/.exec(r.out)?.[1]);
    const freed = Number(/acid-marble .* freed CO2 ([\d.]+) mL/.exec(r.out)?.[1]);
    expect(reacted).toBeGreaterThan(20);
    expect(freed).toBeCloseTo((reacted / 100.09) * 24.465, 0);
    // the zinc in copper sulfate has copper plated on it, Cu 63.55 per Zn 65.38 g/mol
    const m = /granule2 +zinc in copper, [\d.]+ g, ([\d.]+) mg reacted, ([\d.]+) mg plated on it/.exec(r.out);
    expect(m).not.toBeNull();
    expect(Number(m?.[1])).toBeGreaterThan(0.2);
    // both printed to 0.1 mg
    expect(Math.abs(Number(m?.[2]) - (Number(m?.[1]) * 63.55) / 65.38)).toBeLessThan(0.11);
    expect(r.out).toMatch(/gas into the room: CO2 [\d.]+ mL, H2 [\d.]+ mL/);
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

describe('meniscus run: hostile arguments and inputs', () => {
  const ok = 'examples/pour-coloured-water.json';

  it.each([
    ['--until', ''],
    ['--until', ' 5'],
    ['--until', '5 junk'],
    ['--until', '0x10'],
    ['--until', '1e9'],
    ['--dt', ''],
    ['--dt', '0x1'],
    ['--dt', 'Infinity'],
  ])('%s %j exits 2 naming the argument', (flag, value) => {
    const r = runMain(['run', ok, flag, value]);
    expect(r.code).toBe(2);
    expect(r.err.trim().split('\n')).toHaveLength(1);
    expect(r.err).toContain(`${flag}: expected a number between`);
    expect(r.err).toContain(JSON.stringify(value));
  });

  it('an endless input (/dev/zero) is cut at the size limit while reading, quickly', () => {
    const t0 = performance.now();
    const r = runMain(['run', '/dev/zero']);
    expect(r.code).toBe(2);
    expect(r.err).toBe('/dev/zero: (root): the file is larger than 2097152 bytes, the limit\n');
    expect(performance.now() - t0).toBeLessThan(2000);
  });

  it('a FIFO fed without end by another process is cut at the limit, and the writer is let go', () => {
    const fifo = join(dir, 'endless.fifo');
    execFileSync('mkfifo', [fifo]);
    const code = "const fs=require('fs');const fd=fs.openSync(process.argv[1],'w');const b=Buffer.alloc(65536,32);try{for(;;)fs.writeSync(fd,b)}catch{}";
    const writer = spawn(process.execPath, ['-e', code, fifo], { stdio: 'ignore' });
    try {
      const r = runMain(['run', fifo]);
      expect(r.code).toBe(2);
      expect(r.err).toBe(`${fifo}: (root): the file is larger than 2097152 bytes, the limit\n`);
    } finally {
      writer.kill();
    }
  });

  it('a file one byte over the limit is refused; one at the limit is read (and then judged as JSON)', () => {
    const big = file('big.json', `{"title": "${'x'.repeat(2 * 1024 * 1024 - 14)}"}`);
    const r1 = runMain(['run', big]);
    expect(r1.code).toBe(2);
    expect(r1.err).not.toContain('larger than');
    const over = file('over.json', `${' '.repeat(2 * 1024 * 1024)}{}`);
    expect(runMain(['run', over]).err).toContain('larger than 2097152 bytes');
  });

  it('a UTF-8 BOM runs; a UTF-16 file is refused as UTF-16', () => {
    const text = readFileSync(ok, 'utf8');
    const bom = file('bom.json', `\ufeff${text}`);
    expect(runMain(['run', bom, '--until', '0.1']).code).toBe(0);
    const p = join(dir, 'utf16.json');
    writeFileSync(p, Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(text, 'utf16le')]));
    const r = runMain(['run', p]);
    expect(r.code).toBe(2);
    expect(r.err).toBe(`${p}: (root): the file looks like UTF-16 (it has NUL bytes or a UTF-16 byte order mark); save it as UTF-8\n`);
  });

  it('a title with an ANSI escape and a newline is printed escaped, on one line', () => {
    const e = JSON.parse(readFileSync(ok, 'utf8'));
    e.title = 'Hi\u001b[2J\nthere\u202e';
    const r = runMain(['run', file('title.json', e), '--until', '0.1']);
    expect(r.code).toBe(0);
    const first = r.out.split('\n')[0];
    expect(first).toMatch(/^Hi\\u001b\[2J\\u000athere\\u202e — 0\.10 s/);
  });
});
