// Reads a file named on the command line as UTF-8 text, at most `limit` bytes: it reads in
// chunks and stops one byte past the limit, so an endless input (/dev/zero, a FIFO, a pipe)
// never costs more than the limit. On failure it writes one line to stderr —
// `meniscus: cannot read FILE: CODE`, or `FILE: (root): …` when the file is too large — and
// returns null (the caller exits 2). A UTF-8 byte order mark is kept for the parser to skip.

import { closeSync, openSync, readSync } from 'node:fs';
import { cleanLine, LIMITS } from '../experiment/index';

const CHUNK = 64 * 1024;

export function readTextFile(file: string, err: (s: string) => void, limit: number = LIMITS.maxTextLength): string | null {
  let fd: number;
  try {
    fd = openSync(file, 'r');
  } catch (e) {
    err(`${cleanLine(`meniscus: cannot read ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`)}\n`);
    return null;
  }
  const buf = Buffer.allocUnsafe(limit + 1);
  let n = 0;
  try {
    while (n <= limit) {
      const got = readSync(fd, buf, n, Math.min(CHUNK, limit + 1 - n), null);
      if (got === 0) break;
      n += got;
    }
  } catch (e) {
    err(`${cleanLine(`meniscus: cannot read ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`)}\n`);
    return null;
  } finally {
    closeSync(fd);
  }
  if (n > limit) {
    err(`${cleanLine(`${file}: (root): the file is larger than ${limit} bytes, the limit`)}\n`);
    return null;
  }
  return new TextDecoder('utf-8', { ignoreBOM: true }).decode(buf.subarray(0, n));
}
