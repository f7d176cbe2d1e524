// Starts and stops a real Ralph LRS (scripts/ralph.sh) for the tests. No skipping: when Ralph
// cannot start, the test fails with the script's message.
import { execFile } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';

const run = promisify(execFile);
const SCRIPT = join(import.meta.dirname, '../../scripts/ralph.sh');
export const RALPH_USER = 'meniscus';
export const RALPH_PASS = 'meniscus-test';
export const RALPH_AUTH = `Basic ${Buffer.from(`${RALPH_USER}:${RALPH_PASS}`).toString('base64')}`;

export async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      const port = typeof a === 'object' && a ? a.port : 0;
      s.close(() => resolve(port));
    });
  });
}

// biome-ignore lint/suspicious/noExplicitAny: statements as the LRS returns them, read loosely by the tests
export type Stmt = Record<string, any>;

export class Ralph {
  readonly dir = mkdtempSync(join(tmpdir(), 'meniscus-ralph-'));
  constructor(readonly port: number) {}

  get endpoint(): string {
    return `http://127.0.0.1:${this.port}/xAPI/`;
  }

  async start(): Promise<void> {
    try {
      await run('bash', [SCRIPT, 'start', this.dir, String(this.port)], { timeout: 300_000 });
    } catch (e) {
      const err = e as { stderr?: string; message: string };
      throw new Error(`Ralph LRS could not start (scripts/ralph.sh start): ${err.stderr || err.message}`);
    }
  }

  async stop(): Promise<void> {
    await run('bash', [SCRIPT, 'stop', this.dir], { timeout: 30_000 });
  }

  /** Every statement of a registration, in the order the LRS stored them (Ralph's fs backend ignores `ascending`). */
  async statements(registration: string): Promise<Stmt[]> {
    const out: Stmt[] = [];
    let url: string | null = `${this.endpoint}statements?registration=${registration}&ascending=true&limit=100`;
    while (url) {
      const res = await fetch(url, { headers: { Authorization: RALPH_AUTH, 'X-Experience-API-Version': '1.0.3' } });
      if (!res.ok) throw new Error(`GET statements: ${res.status} ${await res.text()}`);
      const body = (await res.json()) as { statements: Stmt[]; more?: string };
      out.push(...body.statements);
      url = body.more ? new URL(body.more, `http://127.0.0.1:${this.port}`).toString() : null;
    }
    return out.sort((a, b) => String(a.stored).localeCompare(String(b.stored)));
  }
}
