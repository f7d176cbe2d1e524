// Reads a file named on the command line; on failure writes `meniscus: cannot read FILE: CODE`
// to stderr and returns null (the caller exits 2).
import { readFileSync } from 'node:fs';

export function readTextFile(file: string, err: (s: string) => void): string | null {
  try {
    return readFileSync(file, 'utf8');
  } catch (e) {
    err(`meniscus: cannot read ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}\n`);
    return null;
  }
}
