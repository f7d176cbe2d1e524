// Errors from loading an experiment file. Every message names the file and the JSON path of
// the field, e.g. `examples/x.json: actions[3].tilt.tilt_deg: expected number between 0 and 180`,
// one line per problem, at most MAX_LINES lines.
// Values taken from the file are quoted with quote(); each line is also cleaned, so no
// control character, bidi override or ANSI escape from a file reaches a terminal.

import type { z } from 'zod';

export interface ExperimentIssue {
  /** JSON path like `actions[3].pour.tilt_deg`; `(root)` for the whole file */
  path: string;
  message: string;
}

const MAX_LINES = 10;

/** C0/C1 controls, DEL, format characters (bidi overrides, zero-width) and line/paragraph separators. */
const UNSAFE = /[\p{Cc}\p{Cf}\u2028\u2029]/gu;
const escapeChar = (c: string) => {
  const cp = c.codePointAt(0) ?? 0;
  return cp > 0xffff ? `\\u{${cp.toString(16)}}` : `\\u${cp.toString(16).padStart(4, '0')}`;
};

/** A value taken from a file, for a message: JSON-quoted, with every unsafe character escaped. */
export function quote(value: unknown): string {
  const s = JSON.stringify(typeof value === 'string' ? value : String(value)) ?? '""';
  return s.replace(UNSAFE, escapeChar);
}

/** One message line with any unsafe character escaped (a last line of defence after quote()). */
export function cleanLine(line: string): string {
  return line.replace(UNSAFE, escapeChar);
}

export class ExperimentError extends Error {
  readonly file: string;
  /** the path of the first issue */
  readonly path: string;
  readonly issues: readonly ExperimentIssue[];

  constructor(file: string, issues: readonly ExperimentIssue[]) {
    const list = issues.length > 0 ? issues : [{ path: '(root)', message: 'invalid experiment' }];
    const lines = list.slice(0, MAX_LINES).map((i) => cleanLine(`${file}: ${i.path}: ${i.message}`));
    if (list.length > MAX_LINES) lines.push(`${file}: … and ${list.length - MAX_LINES} more problems`);
    super(lines.join('\n'));
    this.name = 'ExperimentError';
    this.file = file;
    this.path = list[0].path;
    this.issues = list;
  }
}

/** `['actions', 3, 'pour', 'tilt_deg']` → `actions[3].pour.tilt_deg`. */
export function formatPath(path: readonly PropertyKey[]): string {
  let s = '';
  for (const p of path) {
    if (typeof p === 'number') s += `[${p}]`;
    else {
      const key = String(p);
      s += /^[A-Za-z_$][\w$-]*$/.test(key) ? (s ? `.${key}` : key) : `[${quote(key)}]`;
    }
  }
  return s || '(root)';
}

/**
 * zod issues as `path: message` lines: unknown keys one per key, a union with no matching
 * discriminator as "expected one of …" (or the caller's own wording), a union whose input
 * picks one option by its keys as that option's own problems ("too many checks",
 * not "expected one check"), the rest as zod says.
 */
export function zodIssues(err: z.ZodError, onDiscriminator?: (path: readonly PropertyKey[]) => ExperimentIssue): ExperimentIssue[] {
  const out: ExperimentIssue[] = [];
  collect(err.issues, [], out, onDiscriminator);
  return out;
}

type Issue = z.ZodError['issues'][number];

function collect(issues: readonly Issue[], prefix: readonly PropertyKey[], out: ExperimentIssue[], onDiscriminator?: (path: readonly PropertyKey[]) => ExperimentIssue): void {
  for (const i of issues) {
    const path = [...prefix, ...i.path];
    if (i.code === 'unrecognized_keys') {
      for (const k of i.keys) out.push({ path: formatPath([...path, k]), message: 'unknown field' });
      continue;
    }
    if (i.code === 'invalid_union' && 'note' in i && i.note === 'No matching discriminator') {
      if (onDiscriminator) {
        out.push(onDiscriminator(path));
        continue;
      }
      const opts = 'options' in i && Array.isArray(i.options) ? i.options.map((o) => quote(o)).join(', ') : '';
      out.push({ path: formatPath(path), message: `expected one of ${opts}` });
      continue;
    }
    if (i.code === 'invalid_union' && 'errors' in i && Array.isArray(i.errors)) {
      const chosen = i.errors.filter((opt) => opt.length > 0 && opt.every((e) => !wrongShape(e)));
      if (chosen.length === 1) {
        collect(chosen[0], path, out, onDiscriminator);
        continue;
      }
    }
    out.push({ path: formatPath(path), message: i.message.replace(/^Invalid input: /, '') });
  }
}

/** An issue that says a union's option does not fit the input's shape at all (another key, another type). */
function wrongShape(e: Issue): boolean {
  if (e.path.length === 0) return e.code === 'unrecognized_keys' || e.code === 'invalid_type' || e.code === 'invalid_value' || e.code === 'invalid_union';
  return e.path.length === 1 && e.code === 'invalid_type' && /received undefined$/.test(e.message);
}
