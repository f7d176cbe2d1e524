// The cheap checks that run before zod (bad input): the size of the text, JSON syntax
// with a line and column, and one iterative walk of the parsed value for depth, array and
// string sizes, and prototype-pollution keys. None of them recurses, so no input can blow the
// stack, and each stops at the first problem, so a huge array costs nothing to reject.

import { cleanLine, type ExperimentIssue, formatPath, quote } from './errors';
import { FORBIDDEN_KEYS, LIMITS } from './limits';

/**
 * JSON.parse with the syntax error's line and column, or null and an issue. A UTF-8 byte
 * order mark is skipped; text that decodes with NULs or a mangled UTF-16 mark is refused as
 * UTF-16. The message is one line, with a short excerpt quoted and escaped.
 */
export function parseJsonText(text: string): { value: unknown } | { issue: ExperimentIssue } {
  if (text.length > LIMITS.maxTextLength) {
    return { issue: { path: '(root)', message: `the file is ${text.length} characters long; the limit is ${LIMITS.maxTextLength}` } };
  }
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  if (looksUtf16(body)) {
    return { issue: { path: '(root)', message: 'the file looks like UTF-16 (it has NUL bytes or a UTF-16 byte order mark); save it as UTF-8' } };
  }
  try {
    return { value: JSON.parse(body) };
  } catch (e) {
    const msg = e instanceof Error ? e.message : String(e);
    if (e instanceof RangeError) return { issue: { path: '(root)', message: `nesting too deep (more than ${LIMITS.maxDepth} levels)` } };
    const m = /position (\d+)/.exec(msg);
    const pos = m ? Number(m[1]) : findSyntaxError(body);
    // V8's reason without its echo of the text ("…" is not valid JSON) and position
    const reason = cleanLine(msg.replace(/, (?:\.\.\.)?".*" is not valid JSON$/s, '').replace(/ in JSON at position \d+.*$/s, '')).slice(0, 80);
    return { issue: { path: '(root)', message: `invalid JSON at ${lineCol(body, pos)}: ${reason} (near ${quote(excerpt(body, pos))})` } };
  }
}

/** NULs (UTF-16 of ASCII read as UTF-8) or U+FFFD U+FFFD at the start (the FF FE / FE FF mark read as UTF-8). */
function looksUtf16(text: string): boolean {
  if (text.startsWith('\ufffd\ufffd') || text.charCodeAt(0) === 0xfffe) return true;
  return text.slice(0, 4096).includes('\u0000');
}

/** Up to 12 characters either side of pos, for the message. */
function excerpt(text: string, pos: number): string {
  const a = Math.max(0, pos - 12);
  const b = Math.min(text.length, pos + 12);
  return `${a > 0 ? '…' : ''}${text.slice(a, b)}${b < text.length ? '…' : ''}`;
}

function lineCol(text: string, pos: number): string {
  let line = 1;
  let col = 1;
  for (let i = 0; i < pos && i < text.length; i++) {
    if (text.charCodeAt(i) === 10) {
      line++;
      col = 1;
    } else col++;
  }
  return `line ${line}, column ${col}`;
}

/**
 * The offset of the first character where `text` stops being JSON, for the messages V8 gives
 * without a position. A rough scanner: it tracks strings and brackets, and reports the first
 * token that cannot follow the one before it.
 */
function findSyntaxError(text: string): number {
  const stack: string[] = [];
  // what may come next: 'value', 'key', 'colon', 'comma'
  let expect = 'value';
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i];
    if (c === ' ' || c === '\n' || c === '\r' || c === '\t') {
      i++;
      continue;
    }
    if (expect === 'comma') {
      const top = stack[stack.length - 1];
      if (c === ',' && top) expect = top === '{' ? 'key' : 'value';
      else if ((c === '}' && top === '{') || (c === ']' && top === '[')) stack.pop();
      else return i;
      if (stack.length === 0 && (c === '}' || c === ']')) expect = 'end';
      i++;
      continue;
    }
    if (expect === 'end') return i;
    if (expect === 'colon') {
      if (c !== ':') return i;
      expect = 'value';
      i++;
      continue;
    }
    if (c === '"') {
      const start = i;
      i++;
      while (i < n && text[i] !== '"') i += text[i] === '\\' ? 2 : 1;
      if (i >= n) return start;
      i++;
      expect = expect === 'key' ? 'colon' : stack.length ? 'comma' : 'end';
      continue;
    }
    if (expect === 'key') {
      if (c === '}' && text.slice(0, i).trimEnd().endsWith('{')) {
        stack.pop();
        expect = stack.length ? 'comma' : 'end';
        i++;
        continue;
      }
      return i;
    }
    if (c === '{' || c === '[') {
      stack.push(c);
      expect = c === '{' ? 'key' : 'value';
      i++;
      continue;
    }
    if (c === ']' && stack[stack.length - 1] === '[' && text.slice(0, i).trimEnd().endsWith('[')) {
      stack.pop();
      expect = stack.length ? 'comma' : 'end';
      i++;
      continue;
    }
    const m = /^(?:-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?|true|false|null)/.exec(text.slice(i, i + 400));
    if (!m) return i;
    i += m[0].length;
    expect = stack.length ? 'comma' : 'end';
  }
  return n;
}

/** Walks the parsed JSON without recursion; returns the first structural problem or null. */
export function checkStructure(root: unknown): ExperimentIssue | null {
  // Each entry keeps its parent and key; a path is only built for the problem it reports.
  type Entry = { v: unknown; parent: Entry | null; key: PropertyKey; depth: number };
  const pathOf = (e: Entry | null, extra?: PropertyKey): string => {
    const keys: PropertyKey[] = extra === undefined ? [] : [extra];
    for (let x = e; x?.parent; x = x.parent) keys.push(x.key);
    return formatPath(keys.reverse());
  };
  const stack: Entry[] = [{ v: root, parent: null, key: '', depth: 0 }];
  let nodes = 0;
  while (stack.length > 0) {
    const e = stack.pop()!;
    const v = e.v;
    if (++nodes > LIMITS.maxNodes) return { path: pathOf(e), message: `too many values in the file (more than ${LIMITS.maxNodes})` };
    if (typeof v === 'string') {
      if (v.length > LIMITS.maxStringLength) return { path: pathOf(e), message: `string too long (${v.length} characters; the limit is ${LIMITS.maxStringLength})` };
      continue;
    }
    if (v === null || typeof v !== 'object') continue;
    if (e.depth >= LIMITS.maxDepth) return { path: pathOf(e), message: `nesting too deep (more than ${LIMITS.maxDepth} levels)` };
    const depth = e.depth + 1;
    if (Array.isArray(v)) {
      if (v.length > LIMITS.maxArrayLength) return { path: pathOf(e), message: `array too long (${v.length} entries; the limit is ${LIMITS.maxArrayLength})` };
      for (let i = v.length - 1; i >= 0; i--) {
        const c = v[i];
        // numbers, booleans and nulls need no entry of their own
        if (c !== null && (typeof c === 'object' || typeof c === 'string')) stack.push({ v: c, parent: e, key: i, depth });
        else nodes++;
      }
      continue;
    }
    const keys = Object.keys(v);
    if (keys.length > LIMITS.maxObjectKeys) return { path: pathOf(e), message: `object has too many keys (${keys.length}; the limit is ${LIMITS.maxObjectKeys})` };
    for (const k of keys) {
      if (FORBIDDEN_KEYS.has(k)) return { path: pathOf(e, k), message: `the key ${quote(k)} is not allowed` };
      if (k.length > LIMITS.maxStringLength) return { path: pathOf(e), message: 'key too long' };
    }
    for (let i = keys.length - 1; i >= 0; i--) stack.push({ v: (v as Record<string, unknown>)[keys[i]], parent: e, key: keys[i], depth });
  }
  return null;
}
