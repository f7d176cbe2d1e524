// URL parameters are validated: malformed values fall back to defaults
// and are named in `warnings`; nothing is taken verbatim.
import { describe, expect, it } from 'vitest';
import { parseParams, STRESS_MAX } from '../../src/app/params';

describe('parseParams', () => {
  it('defaults', () => {
    const p = parseParams('');
    expect(p).toMatchObject({ xrEmulate: false, perf: false, particles: 'points', stress: 0, fuzz: false, seed: 1, fuzzRate: 30, ea: false, noAutosave: false, warnings: [] });
  });

  it('reads the bench frame clock: none by default, 90 Hz when asked', () => {
    expect(parseParams('').frameClock).toBeNull();
    expect(parseParams('?frameclock=90')).toMatchObject({ frameClock: 90, warnings: [] });
  });

  it('reads the fuzz and assertion flags', () => {
    const p = parseParams('?fuzz&ea&seed=4294967295&fuzzRate=120&xr=emulate&autosave=off');
    expect(p).toMatchObject({ fuzz: true, ea: true, seed: 4294967295, fuzzRate: 120, xrEmulate: true, noAutosave: true, warnings: [] });
  });

  it.each([
    ['?seed=-1', 'seed'],
    ['?seed=1e3', 'seed'],
    ['?seed=99999999999', 'seed'],
    ['?fuzzRate=0', 'fuzzRate'],
    ['?fuzzRate=NaN', 'fuzzRate'],
    ['?fuzzRate=1e9', 'fuzzRate'],
    ['?stress=Infinity', 'stress'],
    ['?stress=1.5', 'stress'],
    ['?particles=<img src=x onerror=alert(1)>', 'particles'],
    ['?xr=real', 'xr'],
    ['?ea=%3Cscript%3E', 'ea'],
    ['?autosave=on', 'autosave'],
    ['?frameclock=10', 'frameclock'],
    ['?frameclock=1000', 'frameclock'],
    ['?frameclock=ninety', 'frameclock'],
  ])('%s is rejected and named', (search, key) => {
    const p = parseParams(search);
    expect(p.warnings).toHaveLength(1);
    expect(p.warnings[0].startsWith(`?${key}:`)).toBe(true);
    const d = parseParams('');
    expect({ ...p, warnings: [] }).toEqual({ ...d, warnings: [] });
  });

  it('never echoes a value into its warnings', () => {
    const p = parseParams('?particles=<b>x</b>&seed=<svg>');
    expect(p.warnings.join(' ')).not.toMatch(/[<>]/);
  });

  it('survives a huge query', () => {
    const p = parseParams(`?seed=${'9'.repeat(100_000)}`);
    expect(p.seed).toBe(1);
  });
});

describe('parseParams checks each value whole', () => {
  const pad = `5${' '.repeat(63)}junk`;
  it.each([
    [`?stress=${encodeURIComponent(pad)}`, 'stress'],
    [`?fuzzRate=${encodeURIComponent(pad)}`, 'fuzzRate'],
    [`?seed=${encodeURIComponent(pad)}`, 'seed'],
    ['?stress=0x10', 'stress'],
    ['?fuzzRate=0x10', 'fuzzRate'],
    ['?seed=0x10', 'seed'],
    ['?stress=', 'stress'],
    ['?fuzzRate=', 'fuzzRate'],
    ['?seed=', 'seed'],
    ['?stress=%205', 'stress'],
    ['?fuzzRate=5%20', 'fuzzRate'],
    ['?stress=1e3', 'stress'],
    ['?particles=points%00', 'particles'],
  ])('%s is refused with a warning, and the default is kept', (search, key) => {
    const p = parseParams(search);
    expect(p.warnings).toHaveLength(1);
    expect(p.warnings[0].startsWith(`?${key}:`)).toBe(true);
    const d = parseParams('');
    expect({ ...p, warnings: [] }).toEqual({ ...d, warnings: [] });
  });

  it('a long query (an LMS launch URL) is read whole, never cut inside a value', () => {
    const search = `?${'x=1&'.repeat(1022)}stress=50000`;
    expect(search.length).toBeGreaterThan(4096);
    const p = parseParams(search);
    expect(p.stress).toBe(STRESS_MAX);
    expect(p.warnings).toHaveLength(1);
    expect(p.warnings[0]).toContain(`at most ${STRESS_MAX}`);
    const t0 = performance.now();
    expect(parseParams(`?${'y'.repeat(2_000_000)}&seed=7`).seed).toBe(7);
    expect(performance.now() - t0).toBeLessThan(500);
  });

  it('plain decimals still read: ?stress=2000&fuzzRate=2.5', () => {
    expect(parseParams('?stress=2000&fuzzRate=2.5')).toMatchObject({ stress: 2000, fuzzRate: 2.5, warnings: [] });
  });

  it(`?stress above what the particle pool holds runs at the bound (${STRESS_MAX}), and the warning names it`, () => {
    const p = parseParams('?stress=40000');
    expect(p.stress).toBe(STRESS_MAX);
    expect(p.warnings).toHaveLength(1);
    expect(p.warnings[0]).toContain(`at most ${STRESS_MAX} particles/s`);
    expect(parseParams(`?stress=${STRESS_MAX}`)).toMatchObject({ stress: STRESS_MAX, warnings: [] });
  });
});
