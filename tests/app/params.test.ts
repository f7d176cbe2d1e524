// URL parameters are validated (issue 7 "Bad input"): malformed values fall back to defaults
// and are named in `warnings`; nothing is taken verbatim.
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';

describe('parseParams', () => {
  it('defaults', () => {
    const p = parseParams('');
    expect(p).toMatchObject({ xrEmulate: false, perf: false, particles: 'points', stress: 0, fuzz: false, seed: 1, fuzzRate: 30, ea: false, noAutosave: false, warnings: [] });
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
