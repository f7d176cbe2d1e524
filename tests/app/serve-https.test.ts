// scripts/serve.mjs --https: a headset on the LAN needs a secure context. The
// certificate comes from the `selfsigned` library with the LAN addresses as subject alternative
// names, is reused while it covers them, and the TLS server sends the same security headers.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { request } from 'node:https';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { X509Certificate } from 'node:crypto';
import { afterEach, describe, expect, it } from 'vitest';

type Tls = { key: string; cert: string; names: string[]; reused: boolean };
type Serve = {
  startServer(o: { dir: string; port: number; host?: string; tls?: Tls | null }): Promise<{ server: { close(): void }; url: string }>;
  localCertificate(addresses: string[], dir: string): Promise<Tls>;
  parseArgs(argv: string[]): { https: boolean; host: string };
  HEADERS: Record<string, string>;
};
const load = async () => (await import('../../scripts/serve.mjs' as string)) as Serve;

let close: (() => void) | null = null;
afterEach(() => {
  close?.();
  close = null;
});

function get(url: string, ca: string): Promise<{ status: number; headers: Record<string, unknown>; body: string }> {
  return new Promise((resolve, reject) => {
    const req = request(url, { ca, servername: 'localhost' }, (res) => {
      let body = '';
      res.on('data', (d) => (body += d));
      res.on('end', () => resolve({ status: res.statusCode ?? 0, headers: res.headers, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

describe('serve --https', () => {
  it('parses --https and --host', async () => {
    const { parseArgs } = await load();
    expect(parseArgs([])).toEqual({ https: false, host: '127.0.0.1' });
    expect(parseArgs(['--https', '--host'])).toEqual({ https: true, host: '0.0.0.0' });
    expect(parseArgs(['--host', '192.168.0.5', '--https'])).toEqual({ https: true, host: '192.168.0.5' });
  });

  it('makes a certificate for localhost and the LAN addresses, and reuses it', async () => {
    const { localCertificate } = await load();
    const dir = mkdtempSync(join(tmpdir(), 'meniscus-cert-'));
    const a = await localCertificate(['192.168.1.23'], dir);
    const x = new X509Certificate(a.cert);
    expect(x.subjectAltName).toContain('DNS:localhost');
    expect(x.subjectAltName).toContain('IP Address:192.168.1.23');
    expect(x.subjectAltName).toContain('IP Address:127.0.0.1');
    expect(x.checkPrivateKey((await import('node:crypto')).createPrivateKey(a.key))).toBe(true);
    expect(a.reused).toBe(false);
    const b = await localCertificate(['192.168.1.23'], dir);
    expect(b.reused).toBe(true);
    expect(b.cert).toBe(a.cert);
    const c = await localCertificate(['10.0.0.7'], dir);
    expect(c.reused).toBe(false);
    expect(new X509Certificate(c.cert).subjectAltName).toContain('IP Address:10.0.0.7');
  }, 60_000);

  it('serves over TLS with the same security headers', async () => {
    const { startServer, localCertificate, HEADERS } = await load();
    const site = mkdtempSync(join(tmpdir(), 'meniscus-site-'));
    writeFileSync(join(site, 'index.html'), '<!doctype html><title>x</title>');
    const tls = await localCertificate([], mkdtempSync(join(tmpdir(), 'meniscus-cert-')));
    const { server, url } = await startServer({ dir: site, port: 0, tls });
    close = () => server.close();
    expect(url.startsWith('https://127.0.0.1:')).toBe(true);
    const r = await get(url.replace('127.0.0.1', 'localhost'), tls.cert);
    expect(r.status).toBe(200);
    expect(r.body).toContain('<title>x</title>');
    for (const [k, v] of Object.entries(HEADERS)) expect(r.headers[k.toLowerCase()]).toBe(v);
  }, 60_000);
});
