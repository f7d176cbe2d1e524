#!/usr/bin/env node
// A tiny static server for dist/ on 127.0.0.1 with a strict Content-Security-Policy: no
// inline scripts, no eval. PORT (default 5173) picks the port; 0 picks a free one.
// Used by `npm start` and by the browser tests and bench (import { startServer }).
// `--https` serves TLS with a locally generated self-signed certificate (the `selfsigned`
// library; cached in node_modules/.cache/meniscus-https, renewed when the LAN addresses change
// or it is near expiry) — WebXR needs a secure context, which a LAN address over http is not.
// `--host [ADDR]` listens on ADDR (default with the flag: 0.0.0.0, every interface) so a
// headset on the school network can open it: `npm start -- --https --host`.

import { mkdir, open, readFile, writeFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import { createServer as createTlsServer } from 'node:https';
import { networkInterfaces } from 'node:os';
import { pipeline } from 'node:stream';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "worker-src 'self' blob:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "frame-ancestors 'none'",
].join('; ');

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
};

const root = resolve(fileURLToPath(new URL('..', import.meta.url)), 'dist');

/**
 * The headers of every response. COOP `same-origin`: no cross-origin window keeps a handle on
 * the lab's (this server also forbids framing, `frame-ancestors 'none'`). An LMS that launches
 * the SCORM package in a popup from another origin must not send it there: SCORM 1.2 finds its
 * API through `window.opener` (src/lms/scorm12-adapter.ts), which COOP severs; in an iframe
 * COOP does nothing (docs/hardening.md). Permissions-Policy: WebXR for this origin only.
 */
export const HEADERS = {
  'Content-Security-Policy': CSP,
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
  'Cache-Control': 'no-cache',
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Permissions-Policy': 'xr-spatial-tracking=(self), camera=(), microphone=(), geolocation=()',
};

/** The file system the server reads through (a test may pass its own to inject faults). */
const realFiles = { open: (path) => open(path, 'r') };

/**
 * Serves `dir` on host:port; resolves with { server, url }. A file is opened before it is
 * stat'ed and streamed from the open handle, so one deleted or replaced while serving (a
 * rebuild) is a 404 or the old bytes, never a crash; a read error mid-stream ends that response.
 */
export function startServer({ dir = root, port = 5173, host = '127.0.0.1', files = realFiles, tls = null } = {}) {
  const base = resolve(dir);
  const handler = (req, res) => {
    serve(req, res, base, files).catch(() => fail(res, 500));
  };
  const server = tls ? createTlsServer({ key: tls.key, cert: tls.cert }, handler) : createServer(handler);
  return new Promise((resolveP, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const addr = server.address();
      resolveP({ server, url: `${tls ? 'https' : 'http'}://${host}:${typeof addr === 'object' && addr ? addr.port : port}/` });
    });
  });
}

/** This machine's IPv4 addresses other than loopback (where a headset on the LAN finds it). */
export function lanAddresses() {
  const out = [];
  for (const list of Object.values(networkInterfaces())) for (const a of list ?? []) if (a.family === 'IPv4' && !a.internal) out.push(a.address);
  return out;
}

const CERT_DIR = resolve(fileURLToPath(new URL('..', import.meta.url)), 'node_modules', '.cache', 'meniscus-https');

/**
 * A self-signed certificate for localhost, 127.0.0.1 and `addresses`, from the `selfsigned`
 * library (RSA 2048, SHA-256, 180 days), reused while it still covers them and has > 7 days left.
 */
export async function localCertificate(addresses = lanAddresses(), dir = CERT_DIR) {
  const names = ['localhost', '127.0.0.1', ...addresses].sort();
  const meta = join(dir, 'cert.json');
  try {
    const m = JSON.parse(await readFile(meta, 'utf8'));
    if (m.names.join() === names.join() && Date.parse(m.notAfter) - Date.now() > 7 * 864e5) {
      return { key: await readFile(join(dir, 'key.pem'), 'utf8'), cert: await readFile(join(dir, 'cert.pem'), 'utf8'), names, reused: true };
    }
  } catch {
    // none yet, or unreadable: make a new one
  }
  const { default: selfsigned } = await import('selfsigned');
  const notBeforeDate = new Date();
  const notAfterDate = new Date(notBeforeDate.getTime() + 180 * 864e5);
  const altNames = names.map((n) => (/^[\d.]+$/.test(n) ? { type: 7, ip: n } : { type: 2, value: n }));
  const pems = await selfsigned.generate([{ name: 'commonName', value: 'Meniscus lab (local)' }], {
    keySize: 2048,
    algorithm: 'sha256',
    notBeforeDate,
    notAfterDate,
    extensions: [
      { name: 'basicConstraints', cA: false },
      { name: 'keyUsage', digitalSignature: true, keyEncipherment: true },
      { name: 'extKeyUsage', serverAuth: true },
      { name: 'subjectAltName', altNames },
    ],
  });
  await mkdir(dir, { recursive: true });
  await writeFile(join(dir, 'key.pem'), pems.private, { mode: 0o600 });
  await writeFile(join(dir, 'cert.pem'), pems.cert);
  await writeFile(meta, JSON.stringify({ names, notAfter: notAfterDate.toISOString() }));
  return { key: pems.private, cert: pems.cert, names, reused: false };
}

/** `--https` and `--host [ADDR]` from the command line. */
export function parseArgs(argv) {
  const https = argv.includes('--https');
  const i = argv.indexOf('--host');
  let host = '127.0.0.1';
  if (i >= 0) host = argv[i + 1] && !argv[i + 1].startsWith('--') ? argv[i + 1] : '0.0.0.0';
  return { https, host };
}

function fail(res, status) {
  if (res.headersSent) res.destroy();
  else res.writeHead(status, { ...HEADERS, 'Content-Type': 'text/plain' }).end(status === 404 ? 'not found' : '');
}

async function serve(req, res, base, files) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { ...HEADERS, Allow: 'GET, HEAD' }).end();
    return;
  }
  let path;
  try {
    path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
  } catch {
    res.writeHead(400, HEADERS).end();
    return;
  }
  if (path.endsWith('/')) path += 'index.html';
  const file = normalize(join(base, path));
  if (file !== base && !file.startsWith(base + sep)) {
    res.writeHead(403, HEADERS).end();
    return;
  }
  let handle;
  try {
    handle = await files.open(file);
  } catch (e) {
    fail(res, e?.code === 'ENOENT' || e?.code === 'ENOTDIR' || e?.code === 'EISDIR' ? 404 : 500);
    return;
  }
  try {
    const st = await handle.stat();
    if (!st.isFile()) {
      fail(res, 404);
      await handle.close();
      return;
    }
    res.writeHead(200, { ...HEADERS, 'Content-Type': MIME[extname(file)] ?? 'application/octet-stream', 'Content-Length': st.size });
    if (req.method === 'HEAD') {
      res.end();
      await handle.close();
      return;
    }
    // pipeline closes the handle's stream (autoClose) and destroys the response on error
    pipeline(handle.createReadStream(), res, () => {});
  } catch {
    fail(res, 500);
    await handle.close().catch(() => {});
  }
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const port = Number(process.env.PORT ?? 5173);
  const args = parseArgs(process.argv.slice(2));
  const tls = args.https ? await localCertificate() : null;
  const { url, server } = await startServer({ port: Number.isInteger(port) && port >= 0 ? port : 5173, host: args.host, tls });
  console.log(`Meniscus is served at ${url}`);
  if (args.host === '0.0.0.0') {
    const p = server.address().port;
    for (const a of lanAddresses()) console.log(`  on the LAN: ${tls ? 'https' : 'http'}://${a}:${p}/`);
  }
  if (tls) console.log(`  a self-signed certificate for ${tls.names.join(', ')}: accept it once in the headset's browser`);
  else if (args.host !== '127.0.0.1') console.log('  over plain http a LAN address is not a secure context: VR needs --https');
}
