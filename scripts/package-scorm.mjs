#!/usr/bin/env node
// npm run package:scorm — a SCORM 1.2 package of the built app (issue 6): imsmanifest.xml at
// the root, one SCO per shipped lesson (index.html?lms=scorm12&lesson=<id>), every file of
// dist/ listed as the resource's files, zipped with fflate.
//   node scripts/package-scorm.mjs [--dist dist] [--lessons lessons] [--out artifacts/meniscus-scorm12.zip]
import { mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { zipSync } from 'fflate';

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && args[i + 1] ? args[i + 1] : dflt;
};
const root = resolve(dirname(new URL(import.meta.url).pathname), '..');
const dist = resolve(opt('dist', join(root, 'dist')));
const lessonsDir = resolve(opt('lessons', join(root, 'lessons')));
const out = resolve(opt('out', join(root, 'artifacts', 'meniscus-scorm12.zip')));

const fail = (msg) => {
  process.stderr.write(`package:scorm: ${msg}\n`);
  process.exit(1);
};

function walk(dir) {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}

let distFiles;
try {
  distFiles = walk(dist);
} catch {
  fail(`no build in ${dist}; run "npm run build" first`);
}
if (!distFiles.some((f) => relative(dist, f) === 'index.html')) fail(`${dist}/index.html is missing; run "npm run build" first`);

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;').replace(/'/g, '&apos;');
const lessons = readdirSync(lessonsDir)
  .filter((f) => f.endsWith('.json'))
  .sort()
  .map((f) => {
    const d = JSON.parse(readFileSync(join(lessonsDir, f), 'utf8'));
    if (typeof d.id !== 'string' || !/^[A-Za-z0-9_.-]+$/.test(d.id)) fail(`${f}: id: expected an id`);
    return { id: d.id, title: d.title?.en ?? d.id, passAt: d.score?.pass_at ?? 0.6 };
  });
if (lessons.length === 0) fail(`no lessons in ${lessonsDir}`);

const files = distFiles.map((f) => relative(dist, f).split(sep).join('/')).sort();
const fileList = files.map((f) => `      <file href="${esc(f)}"/>`).join('\n');
const items = lessons
  .map((l) => `      <item identifier="ITEM-${esc(l.id)}" identifierref="RES-${esc(l.id)}">
        <title>${esc(l.title)}</title>
        <adlcp:masteryscore>${Math.round(l.passAt * 100)}</adlcp:masteryscore>
      </item>`)
  .join('\n');
const resources = lessons
  .map((l, i) => `    <resource identifier="RES-${esc(l.id)}" type="webcontent" adlcp:scormtype="sco" href="${esc(`index.html?lms=scorm12&lesson=${encodeURIComponent(l.id)}`)}">
${i === 0 ? fileList : '      <dependency identifierref="RES-' + esc(lessons[0].id) + '"/>'}
    </resource>`)
  .join('\n');

const manifest = `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="meniscus-lessons" version="1.0"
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
      <title>Meniscus — virtual chemistry lab</title>
${items}
    </organization>
  </organizations>
  <resources>
${resources}
  </resources>
</manifest>
`;

const entries = { 'imsmanifest.xml': new TextEncoder().encode(manifest) };
for (const f of files) entries[f] = new Uint8Array(readFileSync(join(dist, ...f.split('/'))));
const zip = zipSync(entries, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, zip);
process.stdout.write(`package:scorm: ${out} (${lessons.length} lessons, ${files.length} files, ${(zip.length / 1024).toFixed(0)} kB)\n`);
