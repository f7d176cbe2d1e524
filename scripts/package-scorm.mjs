#!/usr/bin/env node
// npm run package:scorm — SCORM 1.2 packages of the built app, zipped with fflate:
//   - the course: one package, imsmanifest.xml with one item (SCO) per shipped lesson; each item
//     launches the one SCO resource (index.html) with its `parameters` attribute
//     (?lms=scorm12&lesson=<id>), and the mastery score from the lesson's pass mark;
//   - one package per lesson (<per-lesson dir>/meniscus-<id>.zip, one item), for an LMS such as
//     Moodle where a teacher adds one activity at a time.
// The files the SCO shares (every file of dist/ but index.html) are one `asset` resource it depends on.
//   node scripts/package-scorm.mjs [--dist dist] [--lessons lessons] [--out artifacts/meniscus-scorm12.zip]
//                                  [--per-lesson DIR (default: scorm12/ beside --out)]
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { zipSync } from 'fflate';
import { distFiles, esc, failer, options, readLessons, root } from './package-common.mjs';

const opt = options(process.argv.slice(2));
const dist = resolve(opt('dist', join(root, 'dist')));
const lessonsDir = resolve(opt('lessons', join(root, 'lessons')));
const out = resolve(opt('out', join(root, 'artifacts', 'meniscus-scorm12.zip')));
const perLessonDir = resolve(opt('per-lesson', join(dirname(out), 'scorm12')));

const fail = failer('package:scorm');

const distList = distFiles(dist, fail);

const lessons = readLessons(lessonsDir, fail).map((l) => ({ id: l.id, title: l.data.title?.en ?? l.id, passAt: l.passAt }));

const files = distList.map((f) => relative(dist, f).split(sep).join('/')).sort();
const assets = files.filter((f) => f !== 'index.html');

/** imsmanifest.xml (SCORM 1.2 CAM) for these lessons */
function manifest(list, identifier, title) {
  const items = list
    .map((l) => `      <item identifier="ITEM-${esc(l.id)}" identifierref="SCO" parameters="${esc(`?lms=scorm12&lesson=${encodeURIComponent(l.id)}`)}">
        <title>${esc(l.title)}</title>
        <adlcp:masteryscore>${Math.round(l.passAt * 100)}</adlcp:masteryscore>
      </item>`)
    .join('\n');
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${esc(identifier)}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="meniscus">
    <organization identifier="meniscus">
      <title>${esc(title)}</title>
${items}
    </organization>
  </organizations>
  <resources>
    <resource identifier="SCO" type="webcontent" adlcp:scormtype="sco" href="index.html">
      <file href="index.html"/>
      <dependency identifierref="ASSETS"/>
    </resource>
    <resource identifier="ASSETS" type="webcontent" adlcp:scormtype="asset">
${assets.map((f) => `      <file href="${esc(f)}"/>`).join('\n')}
    </resource>
  </resources>
</manifest>
`;
}

const built = Object.fromEntries(files.map((f) => [f, new Uint8Array(readFileSync(join(dist, ...f.split('/'))))]));
function writeZip(path, xml) {
  const zip = zipSync({ 'imsmanifest.xml': new TextEncoder().encode(xml), ...built }, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(path, zip);
  return zip.length;
}

const size = writeZip(out, manifest(lessons, 'meniscus-lessons', 'Meniscus — virtual chemistry lab'));
process.stdout.write(`package:scorm: ${out} (${lessons.length} lessons, ${files.length} files, ${(size / 1024).toFixed(0)} kB)\n`);
for (const l of lessons) writeZip(join(perLessonDir, `meniscus-${l.id}.zip`), manifest([l], `meniscus-${l.id}`, l.title));
process.stdout.write(`package:scorm: ${perLessonDir}/meniscus-<lesson>.zip (one package per lesson: ${lessons.map((l) => l.id).join(', ')})\n`);
