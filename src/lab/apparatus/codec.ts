// Helpers for a kind's log records (kind.ts OpCodec): typed encode/decode for one op, and the
// checks a decoder makes on a record's numbers. The record's layout is the kind's own.

import type { OpCodec } from './kind';
import type { KindOp } from './ops';

/** A codec for op type O, under record code `code`. */
export function codec<O extends { op: string }>(code: number, op: O['op'], encode: (o: O, index: (id: string) => number) => (number | null)[], decode: (a: readonly (number | null)[], name: (i: number) => string) => O): OpCodec {
  return { code, op, encode: encode as unknown as OpCodec['encode'], decode: decode as unknown as (a: readonly (number | null)[], name: (i: number) => string) => KindOp };
}

/** A record's number at i (a null or a missing one reads as NaN, which every handler rejects). */
export function num(a: readonly (number | null)[], i: number): number {
  const v = a[i];
  return typeof v === 'number' ? v : Number.NaN;
}

/** A record's object index at i as an id (through the log's `name`, which throws for a bad index). */
export function id(a: readonly (number | null)[], i: number, name: (i: number) => string): string {
  return name(a[i] as number);
}
