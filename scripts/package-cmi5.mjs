#!/usr/bin/env node
// npm run package:cmi5 — a cmi5 course package of the built app (cmi5 §13 Course
// Structure, §14 Course Package): cmi5.xml at the root of a zip with every file of dist/. One
// AU per shipped lesson: its url is index.html?lesson=<id> (relative, inside the package),
// masteryScore the lesson's pass mark (0..1), moveOn CompletedAndPassed, launchMethod AnyWindow,
// titles and descriptions in Japanese and English. The LMS adds the launch parameters (§8.1).
//   node scripts/package-cmi5.mjs [--dist dist] [--lessons lessons] [--out artifacts/meniscus-cmi5.zip]
//                                 [--course-id IRI] [--au-base IRI]
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { zipSync } from 'fflate';
import { distFiles, esc, failer, options, readLessons, root } from './package-common.mjs';

const opt = options(process.argv.slice(2));
const dist = resolve(opt('dist', join(root, 'dist')));
const lessonsDir = resolve(opt('lessons', join(root, 'lessons')));
const out = resolve(opt('out', join(root, 'artifacts', 'meniscus-cmi5.zip')));
const courseId = opt('course-id', 'https://meniscus.app/xapi/course/lessons');
const auBase = opt('au-base', 'https://meniscus.app/xapi/au/');

const fail = failer('package:cmi5');
if (!/^[a-z][a-z0-9+.-]*:\S+$/i.test(courseId) || !/^[a-z][a-z0-9+.-]*:\S+$/i.test(auBase)) fail('--course-id and --au-base must be IRIs');

const distList = distFiles(dist, fail);

const lang = (t, indent) => `${indent}<langstring lang="ja-JP">${esc(t?.ja ?? '')}</langstring>\n${indent}<langstring lang="en-US">${esc(t?.en ?? '')}</langstring>`;
const lessons = readLessons(lessonsDir, fail).map((l) => ({ id: l.id, title: l.data.title, introduction: l.data.introduction, passAt: l.passAt }));

const aus = lessons
  .map((l) => `  <au id="${esc(auBase + encodeURIComponent(l.id))}" moveOn="CompletedAndPassed" masteryScore="${l.passAt}" launchMethod="AnyWindow">
    <title>
${lang(l.title, '      ')}
    </title>
    <description>
${lang(l.introduction, '      ')}
    </description>
    <url>${esc(`index.html?lesson=${encodeURIComponent(l.id)}`)}</url>
  </au>`)
  .join('\n');
const xml = `<?xml version="1.0" encoding="utf-8"?>
<courseStructure xmlns="https://w3id.org/xapi/profiles/cmi5/v1/CourseStructure.xsd">
  <course id="${esc(courseId)}">
    <title>
${lang({ ja: 'Meniscus — バーチャル化学実験室', en: 'Meniscus — virtual chemistry lab' }, '      ')}
    </title>
    <description>
${lang({ ja: '実験台で試薬を注ぎ、混ぜ、観察するレッスン。', en: 'Lessons at a virtual lab bench: pour, mix and observe.' }, '      ')}
    </description>
  </course>
${aus}
</courseStructure>
`;

const files = distList.map((f) => relative(dist, f).split(sep).join('/')).sort();
const entries = { 'cmi5.xml': new TextEncoder().encode(xml) };
for (const f of files) entries[f] = new Uint8Array(readFileSync(join(dist, ...f.split('/'))));
const zip = zipSync(entries, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, zip);
process.stdout.write(`package:cmi5: ${out} (${lessons.length} AUs, ${files.length} files, ${(zip.length / 1024).toFixed(0)} kB)\n`);
