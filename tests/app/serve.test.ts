// scripts/serve.mjs under faults: a file deleted while it is being served (a rebuild)
// is a 404 and a read error mid-stream ends only that response; the server keeps serving.
// 405 answers say what is allowed; every answer carries COOP and the Permissions-Policy.
import { mkdtempSync, unlinkSync, writeFileSync } from 'node:fs';
import { open } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Readable } from 'node:stream';
import { afterEach, describe, expect, it } from 'vitest';

type Files = { open(path: string): Promise<unknown> };
type Serve = {
  startServer(o: { dir: string; port: number; files?: Files }): Promise<{ server: { close(): void }; url: string }>;
  HEADERS: Record<string, string>;
};
const load = async () => (await import('../../scripts/serve.mjs' as string)) as Serve;

function site(): string {
  const dir = mkdtempSync(join(tmpdir(), 'meniscus-serve-'));
  writeFileSync(join(dir, 'index.html'), '<!doctype html><title>x</title>');
  writeFileSync(join(dir, 'app.js'), 'export const x = 1;\n'.repeat(1000));
  return dir;
}

let close: (() => void) | null = null;
afterEach(() => {
  close?.();
  close = null;
});

async function serve(files?: Files) {
  const { startServer } = await load();
  const dir = site();
  const s = await startServer({ dir, port: 0, files });
  close = () => s.server.close();
  return { dir, url: s.url };
}

describe('the static server', () => {
  it('sends COOP same-origin and a Permissions-Policy allowing WebXR to itself only, with every answer', async () => {
    const { url } = await serve();
    for (const path of ['', 'app.js', 'missing.js']) {
      const res = await fetch(url + path);
      await res.arrayBuffer();
      expect(res.headers.get('cross-origin-opener-policy'), path).toBe('same-origin');
      expect(res.headers.get('permissions-policy'), path).toContain('xr-spatial-tracking=(self)');
    }
  });

  it('answers 405 with Allow: GET, HEAD', async () => {
    const { url } = await serve();
    for (const method of ['POST', 'PUT', 'DELETE', 'OPTIONS']) {
      const res = await fetch(url, { method });
      expect(res.status, method).toBe(405);
      expect(res.headers.get('allow'), method).toBe('GET, HEAD');
    }
  });

  it('a file deleted between the request and the read is a 404, and the server keeps serving', async () => {
    let deleteNext = true;
    const files: Files = {
      open: async (path: string) => {
        if (deleteNext && path.endsWith('app.js')) {
          deleteNext = false;
          unlinkSync(path); // the rebuild wins the race
        }
        return open(path, 'r');
      },
    };
    const { dir, url } = await serve(files);
    const gone = await fetch(`${url}app.js`);
    expect(gone.status).toBe(404);
    writeFileSync(join(dir, 'app.js'), 'export const y = 2;\n');
    const back = await fetch(`${url}app.js`);
    expect(back.status).toBe(200);
    expect(await back.text()).toBe('export const y = 2;\n');
  });

  it('a file deleted after it was opened is still served whole (the open handle keeps it)', async () => {
    const files: Files = {
      open: async (path: string) => {
        const h = await open(path, 'r');
        if (path.endsWith('app.js')) unlinkSync(path);
        return h;
      },
    };
    const { url } = await serve(files);
    const res = await fetch(`${url}app.js`);
    expect(res.status).toBe(200);
    expect((await res.text()).length).toBe('export const x = 1;\n'.length * 1000);
  });

  it('a read error mid-stream ends that response only; the next request is served', async () => {
    let fail = true;
    const files: Files = {
      open: async (path: string) => {
        const h = await open(path, 'r');
        if (!fail || !path.endsWith('app.js')) return h;
        fail = false;
        return {
          stat: () => h.stat(),
          close: () => h.close(),
          createReadStream: () => {
            void h.close();
            return new Readable({
              read() {
                this.destroy(Object.assign(new Error('EIO: i/o error, read'), { code: 'EIO' }));
              },
            });
          },
        };
      },
    };
    const { url } = await serve(files);
    const broken = await fetch(`${url}app.js`).then(
      (r) => r.text().then((t) => t.length, () => -1),
      () => -1,
    );
    expect(broken).not.toBe('export const x = 1;\n'.length * 1000);
    const res = await fetch(`${url}app.js`);
    expect(res.status).toBe(200);
    expect((await res.text()).length).toBe('export const x = 1;\n'.length * 1000);
  });

  it('an open that fails for another reason is a 500 with the security headers, and serving goes on', async () => {
    const { HEADERS } = await load();
    let once = true;
    const files: Files = {
      open: async (path: string) => {
        if (once) {
          once = false;
          throw Object.assign(new Error('EMFILE: too many open files'), { code: 'EMFILE' });
        }
        return open(path, 'r');
      },
    };
    const { url } = await serve(files);
    const res = await fetch(url);
    expect(res.status).toBe(500);
    expect(res.headers.get('content-security-policy')).toBe(HEADERS['Content-Security-Policy']);
    expect((await fetch(url)).status).toBe(200);
  });
});
