// The bad-input corpus: every malformed file is rejected with an error that
// names the file and the field (and, for the hostile classes, says why), on clean lines: no
// control character, bidi override or ANSI escape from a file reaches the output. None takes
// more than a second. The big ones are made here.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ExperimentError, LIMITS, parseExperiment, parseExperimentValue } from '../../src/experiment';

const DIR = 'tests/fixtures/bad-experiments';
/** file → the path its first error names, or { path, message } with a part of the message */
const index = JSON.parse(readFileSync(`${DIR}/index.json`, 'utf8')) as Record<string, string | { path: string; message: string }>;

/** Every line of an error: starts with the file name, and has no control or format character. */
function expectCleanLines(message: string, file: string): void {
  for (const line of message.split('\n')) {
    expect(line.startsWith(`${file}: `), line).toBe(true);
    expect(line, JSON.stringify(line)).not.toMatch(/[\p{Cc}\p{Cf}\u2028\u2029]/u);
  }
}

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
    const want = index[f];
    const path = typeof want === 'string' ? want : want.path;
    it(`rejects ${f} naming ${path}`, () => {
      const e = rejects(readFileSync(`${DIR}/${f}`, 'utf8'), `${DIR}/${f}`, path);
      expectCleanLines(e.message, `${DIR}/${f}`);
      if (typeof want !== 'string') {
        const line = e.message.split('\n').find((l) => l.startsWith(`${DIR}/${f}: ${want.path}: `));
        expect(line, `no line for ${want.path} in:\n${e.message}`).toBeDefined();
        expect(line).toContain(want.message);
      }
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

describe('error output cannot be forged', () => {
  // newline, CR, ANSI clear screen, OSC title + BEL, NUL, C1 CSI, DEL, bidi overrides and
  // isolates, zero width, line separator, BOM, an astral tag character
  const NASTY = ['\n', '\r', '\u001b[2J', '\u001b]0;pwned\u0007', '\u0000', '\u009b31m', '\u007f', '\u202e', '\u2066', '\u200b', '\u2028', '\ufeff', '\u{e0041}'];
  const places: [string, (b: ReturnType<typeof base>, s: string) => void][] = [
    ['a solution id', (b, s) => Object.assign(b.containers[0].contents as object, { solution: `HCl${s}x` })],
    ['a container id', (b, s) => Object.assign(b.containers[1], { id: `B${s}` })],
    ['a reference', (b, s) => b.actions.push({ pour: { from: 'A', into: `B${s}`, tilt_deg: 90, for_s: 1 } })],
    ['a preset', (b, s) => Object.assign(b.containers[1], { preset: `beaker${s}` })],
    ['a colour', (b, s) => Object.assign(b.containers[0].contents as object, { color: `#fff${s}` })],
    ['a key', (b, s) => Object.assign(b.containers[0], { [`x${s}y`]: 1 })],
    ['a mix part', (b, s) => Object.assign(b.containers[0], { contents: { mix: [{ solution: `${s}`, volume_mL: 1 }] } })],
  ];
  for (const [what, put] of places) {
    it(`${what} with control, bidi and escape characters gives one clean line per error`, () => {
      for (const s of NASTY) {
        const b = base();
        put(b, s);
        const e = rejects(JSON.stringify(b), 'x.json', '');
        expectCleanLines(e.message, 'x.json');
        expect(e.message.split('\n')).toHaveLength(e.issues.length);
      }
    });
  }

  it('a raw escape in broken JSON is escaped in the excerpt, on one line with its line and column', () => {
    const e = rejects('{\n  "title": "x",\n  \u001b[2J\u202e\n}', 'x.json', '(root)');
    expect(e.message).toMatch(/^x\.json: \(root\): invalid JSON at line 3, column 3: .* \(near ".*\\u001b\[2J\\u202e.*"\)$/);
    expectCleanLines(e.message, 'x.json');
  });

  it('a UTF-8 byte order mark is accepted; UTF-16 (read as UTF-8) is refused as such', () => {
    const text = JSON.stringify(base());
    expect(parseExperiment(`\ufeff${text}`, 'bom.json').containers).toHaveLength(2);
    const le = new TextDecoder().decode(Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(text, 'utf16le')]));
    expect(rejects(le, 'le.json', '(root)').message).toContain('looks like UTF-16');
    expect(rejects(Buffer.from(text, 'utf16le').toString('utf8'), 'le2.json', '(root)').message).toContain('save it as UTF-8');
  });
});
