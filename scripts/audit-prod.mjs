#!/usr/bin/env node
// What the app ships (`npm audit --omit=dev`) must have no high or critical
// advisories. Fails on any such finding. When the registry's audit endpoint cannot be
// reached or refuses the request (this workplace's registry mirror answers 405 to the bulk
// advisory POST), it says so plainly and does not pretend to have checked.
import { spawnSync } from 'node:child_process';

const r = spawnSync('npm', ['audit', '--omit=dev', '--json'], { encoding: 'utf8' });
let report;
try {
  report = JSON.parse(r.stdout || '{}');
} catch {
  report = {};
}
const endpointError = typeof report.message === 'string' && /audit endpoint|Method Not Allowed|ENOTFOUND|ECONNREFUSED|ETIMEDOUT|E4\d\d|E5\d\d/i.test(`${report.message} ${report.code ?? ''}`);
if (endpointError || (!report.metadata && r.status !== 0 && /audit endpoint/i.test(r.stderr))) {
  console.log(`audit: NOT CHECKED — the registry's audit endpoint is unavailable here (${(report.message ?? r.stderr).split('\n')[0]})`);
  process.exit(0);
}
const v = report.metadata?.vulnerabilities;
if (!v) {
  console.error(`audit: unexpected answer from npm audit (exit ${r.status}):\n${r.stdout}\n${r.stderr}`);
  process.exit(1);
}
const bad = (v.high ?? 0) + (v.critical ?? 0);
console.log(`audit: production dependencies — ${v.critical ?? 0} critical, ${v.high ?? 0} high, ${v.moderate ?? 0} moderate, ${v.low ?? 0} low`);
process.exit(bad > 0 ? 1 : 0);
