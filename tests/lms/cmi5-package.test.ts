// @vitest-environment happy-dom
// npm run package:cmi5 (cmi5 §13–14): cmi5.xml with one AU per shipped lesson (url,
// masteryScore from the lesson's pass mark, moveOn, both languages) zipped with the built app.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';

const script = join(import.meta.dirname, '../../scripts/package-cmi5.mjs');
const lessonsDir = join(import.meta.dirname, '../../lessons');

describe('npm run package:cmi5', () => {
  it('writes cmi5.xml with an AU per lesson around the built files', () => {
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-cmi5-'));
    const dist = join(dir, 'dist');
    mkdirSync(join(dist, 'assets'), { recursive: true });
    writeFileSync(join(dist, 'index.html'), '<!doctype html><title>Meniscus</title>');
    writeFileSync(join(dist, 'assets', 'a.js'), 'console.log(1)');
    const out = join(dir, 'course.zip');
    execFileSync('node', [script, '--dist', dist, '--out', out, '--course-id', 'https://school.example/course/chem'], { encoding: 'utf8' });
    const files = unzipSync(new Uint8Array(readFileSync(out)));
    expect(Object.keys(files).sort()).toEqual(['assets/a.js', 'cmi5.xml', 'index.html']);
    const doc = new DOMParser().parseFromString(new TextDecoder().decode(files['cmi5.xml']), 'application/xml');
    expect(doc.getElementsByTagName('parsererror').length).toBe(0);
    expect(doc.documentElement.getAttribute('xmlns')).toBe('https://w3id.org/xapi/profiles/cmi5/v1/CourseStructure.xsd');
    expect(doc.getElementsByTagName('course')[0].getAttribute('id')).toBe('https://school.example/course/chem');
    const shipped = readdirSync(lessonsDir).filter((f) => f.endsWith('.json')).sort().map((f) => JSON.parse(readFileSync(join(lessonsDir, f), 'utf8')));
    const aus = [...doc.getElementsByTagName('au')];
    expect(aus.map((a) => a.getElementsByTagName('url')[0].textContent)).toEqual(shipped.map((l) => `index.html?lesson=${l.id}`));
    for (const [i, au] of aus.entries()) {
      expect(Number(au.getAttribute('masteryScore'))).toBe(shipped[i].score.pass_at);
      expect(au.getAttribute('moveOn')).toBe('CompletedAndPassed');
      const titles = [...au.getElementsByTagName('title')[0].getElementsByTagName('langstring')].map((s) => [s.getAttribute('lang'), s.textContent]);
      expect(titles).toEqual([['ja-JP', shipped[i].title.ja], ['en-US', shipped[i].title.en]]);
    }
    expect(new Set(aus.map((a) => a.getAttribute('id'))).size).toBe(aus.length);
  });

  it('fails clearly without a build', () => {
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-cmi5-'));
    expect(() => execFileSync('node', [script, '--dist', join(dir, 'nope'), '--out', join(dir, 'x.zip')], { encoding: 'utf8', stdio: 'pipe' })).toThrow(/npm run build/);
  });
});
