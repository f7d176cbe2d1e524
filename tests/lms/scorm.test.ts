// @vitest-environment happy-dom
// SCORM 1.2: the adapter against scorm-again's runtime acting as the LMS, with the
// calls and values asserted; and the package: imsmanifest.xml and the built files in a zip.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { Scorm12API } from 'scorm-again';
import { describe, expect, it } from 'vitest';
import { type LabObservation, LessonPlayer } from '../../src/lesson/index';
import { findScorm12Api, type Scorm12Api, Scorm12Adapter, scormTime } from '../../src/lms/index';
import { loadLesson } from '../lesson/helpers';

const obs = (containers: Record<string, Record<string, unknown>>): LabObservation => ({
  time_s: 1,
  report: { time_s: 1, containers: Object.fromEntries(Object.entries(containers).map(([k, v]) => [k, { volume_mL: 10, ...v }])), totals: { spilled_mL: 0 } },
  events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} },
});

function lms() {
  const api = new Scorm12API({ autocommit: false, lmsCommitUrl: false, logLevel: 5 });
  const calls: string[] = [];
  api.on('LMSInitialize', () => calls.push('LMSInitialize'));
  api.on('LMSSetValue.cmi.*', (k: string, v: string) => calls.push(`set ${k}=${k === 'cmi.suspend_data' ? '…' : v}`));
  api.on('LMSCommit', () => calls.push('LMSCommit'));
  api.on('LMSFinish', () => calls.push('LMSFinish'));
  return { api, calls };
}

describe('SCORM 1.2 against scorm-again', () => {
  it('reports status, score and suspend data, and resumes from suspend data', () => {
    const { api, calls } = lms();
    (window as unknown as { API: unknown }).API = api;
    const found = findScorm12Api(window as never);
    expect(found).toBe(api);
    let t = 1000;
    const scorm = new Scorm12Adapter(found as Scorm12Api, () => t);
    expect(scorm.initialize()).toBeNull();
    expect(api.cmi.core.lesson_status).toBe('incomplete');
    const lesson = loadLesson('04-precipitation.json');
    const player = new LessonPlayer(lesson, { seed: scorm.studentId() ?? 'guest' });
    scorm.connect(player);
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    expect(api.cmi.core.score.raw).toBe('25');
    const suspended = JSON.parse(api.cmi.suspend_data);
    expect(suspended.done).toHaveProperty('agcl');

    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } }));
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'white');
    player.finish();
    t = 1000 + 754_250;
    scorm.finish();
    expect(api.cmi.core.lesson_status).toBe('passed'); // 3 of 4 points ≥ 0.6
    expect(api.cmi.core.score.raw).toBe('75');
    expect(api.cmi.core.score.max).toBe('100');
    expect(calls).toContain('set cmi.core.session_time=0000:12:34.25'); // write-only in SCORM 1.2
    expect(scorm.lastError).toBeNull();
    expect(calls[0]).toBe('LMSInitialize');
    expect(calls.at(-1)).toBe('LMSFinish');
    expect(calls.at(-2)).toBe('LMSCommit');
    expect(calls).toContain('set cmi.core.lesson_status=passed');
    expect(calls.filter((c) => c === 'LMSCommit').length).toBeGreaterThanOrEqual(6);

    // a relaunch: the LMS hands back suspend_data and the player resumes
    const { api: api2 } = lms();
    api2.loadFromJSON({ core: { lesson_status: 'incomplete' }, suspend_data: JSON.stringify(suspended) });
    const again = new Scorm12Adapter(api2 as unknown as Scorm12Api);
    const saved = again.initialize();
    const resumed = LessonPlayer.restore(lesson, saved);
    expect(resumed.state.stepIndex).toBe(1);
  });

  it('writes lesson_location, one interaction per answer, exit=suspend on leaving; reads the learner, language, mastery score and mode', () => {
    const { api, calls } = lms();
    api.loadFromJSON({ core: { student_id: 'stu-42', lesson_mode: 'normal' }, student_preference: { language: 'ja' }, student_data: { mastery_score: '90' } });
    const scorm = new Scorm12Adapter(api as unknown as Scorm12Api);
    scorm.initialize();
    expect([scorm.studentId(), scorm.language(), scorm.masteryScore(), scorm.lessonMode()]).toEqual(['stu-42', 'ja', 0.9, 'normal']);
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: 'stu-42', passAt: scorm.masteryScore() ?? undefined });
    scorm.connect(player);
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    expect(api.cmi.core.lesson_location).toBe('pbi2');
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } }));
    expect(api.cmi.core.lesson_location).toBe('questions');
    player.answer('agcl-colour', 'yellow');
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'white');
    player.finish();
    // SCORM 1.2 interactions are write-only: read what the SCO wrote, n by n
    const wrote = (n: number, k: string) => calls.find((c) => c.startsWith(`set cmi.interactions.${n}.${k}=`))?.split('=')[1];
    const rows = [0, 1, 2].map((n) => [wrote(n, 'id'), wrote(n, 'type'), wrote(n, 'student_response'), wrote(n, 'result'), wrote(n, 'correct_responses.0.pattern')]);
    expect(api.cmi.interactions._count).toBe(3);
    expect(rows).toEqual([
      ['agcl-colour', 'choice', 'yellow', 'wrong', 'white'],
      ['agcl-colour', 'choice', 'white', 'correct', 'white'],
      ['pbi2-colour', 'choice', 'white', 'wrong', 'yellow'],
    ]);
    expect(api.cmi.core.lesson_status).toBe('failed'); // 3 of 4 = 75 < the LMS's 90
    scorm.finish();
    expect(calls).toContain('set cmi.core.exit=suspend'); // write-only in SCORM 1.2
    expect(calls.at(-1)).toBe('LMSFinish');
    expect(scorm.lastError).toBeNull();
  });

  it('in browse mode marks the SCO browsed and never passed or failed; in review mode writes nothing', () => {
    for (const mode of ['browse', 'review'] as const) {
      const { api, calls } = lms();
      api.loadFromJSON({ core: { lesson_mode: mode } });
      const scorm = new Scorm12Adapter(api as unknown as Scorm12Api);
      scorm.initialize();
      const player = new LessonPlayer(loadLesson('04-precipitation.json'));
      scorm.connect(player);
      const before = calls.length;
      player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } }));
      player.answer('agcl-colour', 'white');
      player.answer('pbi2-colour', 'yellow');
      expect(player.state.status).toBe('passed');
      const sets = calls.slice(before).filter((c) => c.startsWith('set '));
      if (mode === 'browse') {
        expect(sets.filter((c) => c.startsWith('set cmi.core.lesson_status')).every((c) => c.endsWith('=browsed'))).toBe(true);
        expect(sets.some((c) => c.startsWith('set cmi.core.score'))).toBe(false);
      } else expect(sets).toEqual([]);
    }
  });

  it('Start again: the status goes back to incomplete, the score to 0, suspend_data to the fresh start', () => {
    const { api } = lms();
    const scorm = new Scorm12Adapter(api as unknown as Scorm12Api);
    scorm.initialize();
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: 'stu-9' });
    scorm.connect(player);
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } }));
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'yellow');
    expect(api.cmi.core.lesson_status).toBe('passed');
    player.reset();
    expect(api.cmi.core.lesson_status).toBe('incomplete');
    expect(api.cmi.core.score.raw).toBe('0');
    expect(JSON.parse(api.cmi.suspend_data)).toMatchObject({ done: {}, answers: {}, finished: false, seed: 'stu-9' });
    expect(api.cmi.core.lesson_location).toBe('agcl');
  });

  it('fails the lesson when the score is below the pass mark', () => {
    const { api } = lms();
    const scorm = new Scorm12Adapter(api as unknown as Scorm12Api);
    scorm.initialize();
    const player = new LessonPlayer(loadLesson('04-precipitation.json'));
    scorm.connect(player);
    player.finish();
    scorm.finish();
    expect(api.cmi.core.lesson_status).toBe('failed');
    expect(api.cmi.core.score.raw).toBe('0');
  });

  it('formats CMITimespan', () => {
    expect(scormTime(0)).toBe('0000:00:00.00');
    expect(scormTime(3_723_500)).toBe('0001:02:03.50');
  });
});

describe('npm run package:scorm', () => {
  it('zips imsmanifest.xml (SCORM 1.2): one item per lesson launching the SCO with its parameters, the shared files as an asset; and one package per lesson', () => {
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-scorm-'));
    const dist = join(dir, 'dist');
    mkdirSync(join(dist, 'assets'), { recursive: true });
    writeFileSync(join(dist, 'index.html'), '<!doctype html><title>Meniscus</title>');
    writeFileSync(join(dist, 'assets', 'app & co.js'), 'console.log(1)');
    const out = join(dir, 'pkg.zip');
    const script = join(import.meta.dirname, '../../scripts/package-scorm.mjs');
    execFileSync('node', [script, '--dist', dist, '--out', out], { encoding: 'utf8' });
    const files = unzipSync(new Uint8Array(readFileSync(out)));
    expect(Object.keys(files).sort()).toEqual(['assets/app & co.js', 'imsmanifest.xml', 'index.html']);
    const xml = new TextDecoder().decode(files['imsmanifest.xml']);
    expect(xml).toContain('<schemaversion>1.2</schemaversion>');
    const doc = new DOMParser().parseFromString(xml, 'application/xml');
    expect(doc.getElementsByTagName('parsererror').length).toBe(0);
    const items = [...doc.getElementsByTagName('item')];
    expect(items.length).toBeGreaterThanOrEqual(6);
    const titration = items.find((i) => i.getAttribute('identifier') === 'ITEM-acid-base-titration');
    expect(titration?.getAttribute('parameters')).toBe('?lms=scorm12&lesson=acid-base-titration');
    expect(titration?.getAttribute('identifierref')).toBe('SCO');
    const resources = [...doc.getElementsByTagName('resource')];
    expect(resources.map((r) => [r.getAttribute('identifier'), r.getAttribute('adlcp:scormtype'), r.getAttribute('href')])).toEqual([
      ['SCO', 'sco', 'index.html'],
      ['ASSETS', 'asset', null],
    ]);
    expect(resources[1].getElementsByTagName('file')[0].getAttribute('href')).toBe('assets/app & co.js');
    expect(resources[0].getElementsByTagName('dependency')[0].getAttribute('identifierref')).toBe('ASSETS');
    // one package per lesson, for an LMS that takes one activity at a time
    const one = unzipSync(new Uint8Array(readFileSync(join(dir, 'scorm12', 'meniscus-precipitation.zip'))));
    const oneDoc = new DOMParser().parseFromString(new TextDecoder().decode(one['imsmanifest.xml']), 'application/xml');
    expect([...oneDoc.getElementsByTagName('item')].map((i) => i.getAttribute('parameters'))).toEqual(['?lms=scorm12&lesson=precipitation']);
    expect(Object.keys(one).sort()).toEqual(['assets/app & co.js', 'imsmanifest.xml', 'index.html']);
  });

  it('fails clearly without a build', () => {
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-scorm-'));
    const script = join(import.meta.dirname, '../../scripts/package-scorm.mjs');
    expect(() => execFileSync('node', [script, '--dist', join(dir, 'nope'), '--out', join(dir, 'x.zip')], { encoding: 'utf8', stdio: 'pipe' })).toThrow(/npm run build/);
  });
});
