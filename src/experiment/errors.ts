// Errors from loading an experiment file. Every message names the file and the JSON path of
// the field, e.g. `examples/x.json: actions[3].tilt.tilt_deg: expected number between 0 and 180`,
// one line per problem, at most MAX_LINES lines (issue 2, validation; issue 7, bad input).

import type { z } from 'zod';

export interface ExperimentIssue {
  /** JSON path like `actions[3].pour.tilt_deg`; `(root)` for the whole file */
  path: string;
  message: string;
}

const MAX_LINES = 10;

export class ExperimentError extends Error {
  readonly file: string;
  /** the path of the first issue */
  readonly path: string;
  readonly issues: readonly ExperimentIssue[];

  constructor(file: string, issues: readonly ExperimentIssue[]) {
    const list = issues.length > 0 ? issues : [{ path: '(root)', message: 'invalid experiment' }];
    const lines = list.slice(0, MAX_LINES).map((i) => `${file}: ${i.path}: ${i.message}`);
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
      s += /^[A-Za-z_$][\w$-]*$/.test(key) ? (s ? `.${key}` : key) : `[${JSON.stringify(key)}]`;
    }
  }
  return s || '(root)';
}

/**
 * zod issues as `path: message` lines: unknown keys one per key, a union with no matching
 * discriminator as "expected one of …" (or the caller's own wording), the rest as zod says.
 */
export function zodIssues(err: z.ZodError, onDiscriminator?: (path: readonly PropertyKey[]) => ExperimentIssue): ExperimentIssue[] {
  const out: ExperimentIssue[] = [];
  for (const i of err.issues) {
    if (i.code === 'unrecognized_keys') {
      for (const k of i.keys) out.push({ path: formatPath([...i.path, k]), message: 'unknown field' });
      continue;
    }
    if (i.code === 'invalid_union' && 'note' in i && i.note === 'No matching discriminator') {
      if (onDiscriminator) {
        out.push(onDiscriminator(i.path));
        continue;
      }
      const opts = 'options' in i && Array.isArray(i.options) ? i.options.map((o) => JSON.stringify(o)).join(', ') : '';
      out.push({ path: formatPath(i.path), message: `expected one of ${opts}` });
      continue;
    }
    out.push({ path: formatPath(i.path), message: i.message.replace(/^Invalid input: /, '') });
  }
  return out;
}
