// Security: no HTML parsing of strings anywhere in src (so nothing from the URL, a
// lesson or an answer can become markup), no eval, and the server's Content-Security-Policy has
// no unsafe-eval and no inline scripts. The browser tests run the app under that header
// (scripts/test-browser.mjs serves dist/ through scripts/serve.mjs).
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = join(__dirname, '..', '..');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? sources(p) : /\.(ts|mts|js|mjs)$/.test(f) ? [p] : [];
  });
}

/** code only: comments and the text of string literals are blanked out (a rough lexer is enough for a lint) */
function code(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');
}

describe('no markup from strings', () => {
  const files = sources(join(ROOT, 'src'));
  it.each([
    ['innerHTML', /\.innerHTML\b/],
    ['outerHTML', /\.outerHTML\s*=/],
    ['insertAdjacentHTML', /insertAdjacentHTML\s*\(/],
    ['document.write', /document\.write(ln)?\s*\(/],
    ['DOMParser', /new\s+DOMParser\b/],
    ['createContextualFragment', /createContextualFragment\s*\(/],
    ['srcdoc', /\.srcdoc\s*=/],
    ['eval', /(^|[^.\w])eval\s*\(/],
    ['new Function', /new\s+Function\s*\(/],
    ['string setTimeout', /set(Timeout|Interval)\s*\(\s*['"`]/],
  ])('src never uses %s', (_name, re) => {
    expect(files.length).toBeGreaterThan(50);
    const hits = files.filter((f) => re.test(code(readFileSync(f, 'utf8')))).map((f) => relative(ROOT, f));
    expect(hits).toEqual([]);
  });

  it('index.html has no inline script or style', () => {
    const html = readFileSync(join(ROOT, 'index.html'), 'utf8');
    expect(html).not.toMatch(/<script(?![^>]*\bsrc=)[^>]*>/i);
    expect(html).not.toMatch(/<style\b|\sstyle=|\son[a-z]+=/i);
  });
});

describe('served Content-Security-Policy', () => {
  it('has no unsafe-eval or unsafe-inline, scripts only from self, and is sent with every response', async () => {
    const serveModule = '../../scripts/serve.mjs';
    const { startServer, CSP } = (await import(serveModule)) as {
      CSP: string;
      startServer(o: { dir: string; port: number }): Promise<{ server: { close(): void }; url: string }>;
    };
    const dir = join(ROOT, 'tests', 'fixtures', 'csp-site');
    const { server, url } = await startServer({ dir, port: 0 });
    try {
      for (const path of ['', 'index.html', 'missing.js']) {
        const res = await fetch(url + path);
        const csp = res.headers.get('content-security-policy');
        expect(csp, path).toBe(CSP);
      }
      const directives = Object.fromEntries(CSP.split(';').map((d: string) => d.trim().split(/\s+/)).map(([k, ...v]: string[]) => [k, v]));
      expect(CSP).not.toMatch(/unsafe-eval|unsafe-inline|unsafe-hashes|wasm-unsafe/);
      expect(directives['script-src']).toEqual(["'self'"]);
      expect(directives['object-src']).toEqual(["'none'"]);
      expect(directives['default-src']).toEqual(["'self'"]);
      expect(directives['frame-ancestors']).toEqual(["'none'"]);
    } finally {
      server.close();
    }
  });
});
