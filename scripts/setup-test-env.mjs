#!/usr/bin/env node
// `npm test`'s pretest ("set-up on a fresh machine"): makes sure what the tests need
// is on this machine, quickly when it already is, so `npm ci && npm test` works on a fresh
// Debian machine as the README promises:
//   - Debian packages: chromium (the browser tests), Mesa (faster headless WebGL), a CJK font
//     (the Japanese UI), python3-venv (the Ralph LRS); installed with apt-get when running as
//     root, otherwise the one command to run is printed and the tests stop (exit 1);
//   - the Ralph venv (scripts/ralph.sh install; a no-op when it exists);
//   - the production dependency audit (scripts/audit-prod.mjs; NOT CHECKED when the registry
//     refuses, as this workplace's mirror does).
// MENISCUS_SKIP_SETUP=1 skips it (a machine set up some other way).

import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';

const repo = join(import.meta.dirname, '..');
if (process.env.MENISCUS_SKIP_SETUP === '1') process.exit(0);

const PACKAGES = ['chromium', 'libgl1-mesa-dri', 'libegl-mesa0', 'fonts-noto-cjk', 'python3-venv'];

function installed(pkg) {
  const r = spawnSync('dpkg-query', ['-W', `-f=${'$'}{Status}`, pkg], { encoding: 'utf8' });
  return r.status === 0 && r.stdout.includes('install ok installed');
}

const hasDpkg = spawnSync('dpkg-query', ['--version']).status === 0;
const missing = hasDpkg ? PACKAGES.filter((p) => !installed(p)) : existsSync('/usr/bin/chromium') ? [] : ['chromium'];
if (missing.length) {
  const cmd = `apt-get install -y ${missing.join(' ')}`;
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!root || !hasDpkg) {
    console.error(`setup: the tests need ${missing.join(', ')}. Run:\n\n  sudo apt-get update && sudo ${cmd}\n\nthen npm test again (MENISCUS_SKIP_SETUP=1 skips this check).`);
    process.exit(1);
  }
  console.log(`setup: installing ${missing.join(' ')}`);
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  execFileSync('apt-get', ['update', '-qq'], { stdio: 'inherit', env });
  execFileSync('apt-get', ['install', '-y', '-qq', ...missing], { stdio: ['ignore', 'ignore', 'inherit'], env });
}

execFileSync(join(repo, 'scripts', 'ralph.sh'), ['install'], { stdio: 'inherit', cwd: repo });
execFileSync(process.execPath, [join(repo, 'scripts', 'audit-prod.mjs')], { stdio: 'inherit', cwd: repo });
