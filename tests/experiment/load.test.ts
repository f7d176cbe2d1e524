import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ExperimentError, parseExperiment } from '../../src/experiment';
import { fromObject, load } from './helpers';

const ISSUE_EXAMPLE = 'examples/pour-coloured-water.json';

describe('parseExperiment', () => {
  it('accepts the README example and normalises it to SI', () => {
    const e = load(ISSUE_EXAMPLE);
    expect(e.title).toBe('Pour coloured water into an empty beaker');
    expect(e.untilS).toBe(20);
    const [A, B] = e.containers;
    expect(A.preset).toBe('beaker-250');
    expect(A.contents.volume).toBeCloseTo(150e-6, 12);
    expect(A.contents.color).toBe('#3a7bd5');
    expect(B.shape.kind).toBe('cylinder');
    expect(B.shape.profile.radiusAt(0)).toBeCloseTo(0.035, 12);
    expect(B.shape.profile.height).toBeCloseTo(0.095, 12);
    expect(B.pose.position.x).toBeCloseTo(0.14, 12);
    expect(B.contents.volume).toBe(0);
    expect(e.actions.map((a) => a.kind)).toEqual(['pour', 'tilt', 'tilt', 'shake', 'keyframes']);
    const tilt = e.actions[1];
    expect(tilt.kind === 'tilt' && tilt.tilt).toBeCloseTo((40 * Math.PI) / 180, 12);
    expect(e.rods.map((r) => r.id)).toEqual(['rod']);
  });

  it('parses every example in examples/', () => {
    const files = readdirSync('examples').filter((f) => f.endsWith('.json'));
    expect(files.length).toBeGreaterThanOrEqual(5);
    for (const f of files) expect(() => load(`examples/${f}`), f).not.toThrow();
  });

  it('reads solutions, mixes and droppers', () => {
    const e = load('examples/titration-drips.json');
    const flask = e.containers[0];
    expect(flask.contents.parts).toEqual([{ solution: 'HCl', concM: 0.1, volume: expect.closeTo(25e-6, 12) }]);
    expect(flask.contents.color).toBeNull();
    expect(e.droppers.map((d) => [d.id, d.solution, d.concM])).toEqual([
      ['php', 'phenolphthalein', null],
      ['base', 'NaOH', 0.1],
    ]);
    expect(e.droppers[1].dropVolume).toBeCloseTo(0.05e-6, 15);
    const ag = load('examples/precipitate-agcl.json').containers[1];
    expect(ag.contents.parts.map((p) => p.solution)).toEqual(['AgNO3', 'water']);
    expect(ag.contents.volume).toBeCloseTo(15e-6, 12);
  });

  it('takes the stockroom from the caller', () => {
    const text = readFileSync('examples/titration-drips.json', 'utf8');
    expect(() => parseExperiment(text, 't.json', { knownSolutions: ['HCl', 'NaOH'] })).toThrow(/droppers\[0\]\.solution: unknown solution "phenolphthalein"/);
    expect(() => parseExperiment(text, 't.json', { knownSolutions: ['HCl', 'NaOH', 'phenolphthalein'] })).not.toThrow();
  });

  it('starts an action without at_s when the one before it ends', () => {
    const e = load('examples/shake-and-settle.json');
    expect(e.actions.map((a) => [a.start, a.end])).toEqual([
      [0.5, expect.closeTo(1.3, 12)],
      [expect.closeTo(1.3, 12), expect.closeTo(3.3, 12)],
      [expect.closeTo(3.3, 12), expect.closeTo(4.8, 12)],
      [expect.closeTo(4.8, 12), expect.closeTo(5.6, 12)],
      [expect.closeTo(5.6, 12), expect.closeTo(10.6, 12)],
    ]);
  });

  it('defaults until_s to 2 s after the last action', () => {
    const e = fromObject({ containers: [{ id: 'A', preset: 'beaker-100', position_mm: [0, 0, 0] }], actions: [{ at_s: 1, move: { object: 'A', to_mm: [10, 0, 0], over_s: 2 } }] });
    expect(e.untilS).toBe(5);
  });

  it('formats errors as file: path: expected …, one line each', () => {
    const bad = { containers: [{ id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0] }], actions: [{ at_s: 1, tilt: { container: 'A', tilt_deg: 200, over_s: 1 } }, { at_s: 'x', wait: { for_s: 1 } }] };
    try {
      fromObject(bad, 'examples/x.json');
      expect.unreachable();
    } catch (e) {
      expect(e).toBeInstanceOf(ExperimentError);
      const err = e as ExperimentError;
      expect(err.file).toBe('examples/x.json');
      expect(err.path).toBe('actions[0].tilt.tilt_deg');
      expect(err.message.split('\n')).toEqual([
        'examples/x.json: actions[0].tilt.tilt_deg: expected number between 0 and 180',
        'examples/x.json: actions[1].at_s: expected seconds between 0 and 3600',
      ]);
    }
  });

  it('caps the message at ten lines', () => {
    const containers = Array.from({ length: 20 }, (_, i) => ({ id: `c${i}`, preset: 'nope', position_mm: [0, 0, 0] }));
    try {
      fromObject({ containers });
      expect.unreachable();
    } catch (e) {
      const lines = (e as Error).message.split('\n');
      expect(lines.length).toBe(11);
      expect(lines[10]).toMatch(/and 10 more problems/);
    }
  });

  it('gives the line and column of a JSON syntax error', () => {
    expect(() => parseExperiment('{\n  "title": "x",\n  "containers": [}\n', 'f.json')).toThrow(/^f\.json: \(root\): invalid JSON at line 3, column 18/);
    expect(() => parseExperiment('{"a": 1', 'f.json')).toThrow(/invalid JSON at line 1, column/);
  });
});
