// The bad-input corpus (issue 7): every malformed file is rejected with an error that names
// the file and the field, and none takes more than a second. The big ones are made here.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ExperimentError, LIMITS, parseExperiment, parseExperimentValue } from '../../src/experiment';

const DIR = 'tests/fixtures/bad-experiments';
const index = JSON.parse(readFileSync(`${DIR}/index.json`, 'utf8')) as Record<string, string>;

function rejects(text: string, file: string, path: string): ExperimentError {
  const t0 = performance.now();
  let err: unknown;
  try {
    parseExperiment(text, file);
  } catch (e) {
    err = e;
  }
  const ms = performance.now() - t0;
  expect(err, `${file} was accepted`).toBeInstanceOf(ExperimentError);
  const e = err as ExperimentError;
  expect(ms, `${file} took ${ms} ms`).toBeLessThan(1000);
  expect(e.message.startsWith(`${file}: `), e.message).toBe(true);
  expect(e.message, file).toContain(`${path}`);
  return e;
}

const base = () => ({
  containers: [
    { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 100, color: '#112233' } },
    { id: 'B', preset: 'beaker-250', position_mm: [150, 0, 0] },
  ],
  actions: [] as unknown[],
});

describe('the bad-experiment corpus', () => {
  const files = Object.keys(index);
  it('has at least 50 files', () => {
    expect(files.length).toBeGreaterThanOrEqual(50);
  });
  for (const f of files) {
    it(`rejects ${f} naming ${index[f]}`, () => {
      rejects(readFileSync(`${DIR}/${f}`, 'utf8'), `${DIR}/${f}`, index[f]);
    });
  }
});

describe('generated bad input', () => {
  it('a million actions (as text: over the size cap)', () => {
    const text = JSON.stringify({ ...base(), actions: Array.from({ length: 1e6 }, () => ({ wait: { for_s: 1 } })) });
    expect(rejects(text, 'million.json', '(root)').message).toMatch(/limit is/);
  });

  it('a million actions (already parsed): rejected at the array without looking inside', () => {
    const value = { ...base(), actions: Array.from({ length: 1e6 }, () => ({ wait: { for_s: 1 } })) };
    const t0 = performance.now();
    expect(() => parseExperimentValue(value, 'million.json')).toThrow(/million\.json: actions: array too long \(1000000 entries/);
    expect(performance.now() - t0).toBeLessThan(1000);
  });

  it('more actions than the schema allows', () => {
    const text = JSON.stringify({ ...base(), actions: Array.from({ length: LIMITS.maxActions + 1 }, () => ({ wait: { for_s: 0.01 } })) });
    expect(rejects(text, 'many.json', 'actions').message).toMatch(/at most 2000 actions/);
  });

  it('too many keyframes', () => {
    const frames = Array.from({ length: LIMITS.maxKeyframes + 1 }, (_, i) => ({ t_s: i * 0.01, position_mm: [0, 0, 0] }));
    const text = JSON.stringify({ ...base(), actions: [{ keyframes: { object: 'A', frames } }] });
    rejects(text, 'frames.json', 'actions[0].keyframes.frames');
  });

  it('10 000 keyframes, the most allowed, load quickly', () => {
    const frames = Array.from({ length: LIMITS.maxKeyframes }, (_, i) => ({ t_s: i * 0.01, position_mm: [i % 100, 0, 0] }));
    const text = JSON.stringify({ ...base(), actions: [{ keyframes: { object: 'A', frames } }] });
    const t0 = performance.now();
    expect(parseExperiment(text, 'frames.json').actions[0].end).toBeCloseTo(99.99, 9);
    expect(performance.now() - t0).toBeLessThan(1000);
  });

  it('100 000 levels of nesting', () => {
    const text = `{"containers": ${'['.repeat(100_000)}${']'.repeat(100_000)}}`;
    rejects(text, 'deep.json', 'containers');
  });

  it('deep nesting of objects inside a valid-looking action', () => {
    let inner = '1';
    for (let i = 0; i < 5000; i++) inner = `{"a": ${inner}}`;
    const text = `{"containers": [], "actions": [{"wait": ${inner}}]}`;
    expect(rejects(text, 'deep2.json', 'actions[0].wait.a').message).toMatch(/nesting too deep/);
  });

  it('a huge string', () => {
    const text = JSON.stringify({ ...base(), title: 'x'.repeat(500_000) });
    rejects(text, 'string.json', 'title');
  });

  it('a file over the size cap', () => {
    const text = `{"title": "x", "pad": "${' '.repeat(LIMITS.maxTextLength)}"}`;
    rejects(text, 'big.json', '(root)');
  });

  it('a huge position array', () => {
    const b = base();
    (b.containers[0] as { position_mm: number[] }).position_mm = Array.from({ length: 1e6 }, () => 0);
    rejects(JSON.stringify(b), 'pos.json', 'containers[0].position_mm');
  });

  it('an object with a great many keys', () => {
    const o: Record<string, number> = {};
    for (let i = 0; i < 100_000; i++) o[`k${i}`] = i;
    rejects(JSON.stringify({ ...base(), extra: o }), 'keys.json', 'extra');
  });

  it('absurd numbers: 1e999 parses to Infinity and is refused', () => {
    const text = JSON.stringify(base()).replace('"position_mm":[0,0,0]', '"position_mm":[1e999,0,0]');
    rejects(text, 'inf.json', 'containers[0].position_mm[0]');
  });

  it('__proto__ does not reach any prototype', () => {
    const text = '{"__proto__": {"polluted": 1}, "containers": []}';
    rejects(text, 'proto.json', '__proto__');
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });
});
