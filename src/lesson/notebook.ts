// The lab notebook: a timestamped log of actions and measurements (drops, volume
// moved, pH readings, steps done, answers), exported as CSV or JSON, and the titration curve
// (pH against the volume added) read from it. Observable: the notebook panel's live plot
// subscribes. Credentials and launch parameters never go in here.

export type NotebookKind = 'drop' | 'moved' | 'pH' | 'step' | 'answer' | 'hint' | 'note';

export interface NotebookEntry {
  /** simulated lab time, s */
  t_s: number;
  kind: NotebookKind;
  container?: string;
  dropper?: string;
  /** mL: a drop's volume, or the change of a container's volume (negative: out) */
  volume_mL?: number;
  pH?: number;
  /** mL added to `container` so far (pH readings) */
  added_mL?: number;
  /** a step or question id, an answer, a note */
  detail?: string;
}

export interface CurvePoint {
  added_mL: number;
  pH: number;
}

const COLUMNS = ['t_s', 'kind', 'container', 'dropper', 'volume_mL', 'pH', 'added_mL', 'detail'] as const;
const MAX_ENTRIES = 100_000;

export class Notebook {
  private readonly list: NotebookEntry[] = [];
  private readonly listeners = new Set<(e: NotebookEntry) => void>();

  get entries(): readonly NotebookEntry[] {
    return this.list;
  }

  add(e: NotebookEntry): void {
    if (this.list.length >= MAX_ENTRIES) this.list.splice(0, this.list.length - MAX_ENTRIES + 1);
    const entry = { ...e, t_s: round(e.t_s, 3) };
    this.list.push(entry);
    for (const l of this.listeners) l(entry);
  }

  /** Calls `fn` with each new entry; returns the unsubscribe function. */
  subscribe(fn: (e: NotebookEntry) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  clear(): void {
    this.list.length = 0;
  }

  /** pH against the volume added to `container`, in the order measured. */
  titrationCurve(container: string): CurvePoint[] {
    const out: CurvePoint[] = [];
    for (const e of this.list) if (e.kind === 'pH' && e.container === container && e.pH !== undefined) out.push({ added_mL: e.added_mL ?? 0, pH: e.pH });
    return out;
  }

  toJSON(): { version: 1; entries: NotebookEntry[] } {
    return { version: 1, entries: this.list.map((e) => ({ ...e })) };
  }

  toJSONText(): string {
    return JSON.stringify(this.toJSON(), null, 2);
  }

  /** RFC 4180 CSV with a header row; text cells that a spreadsheet would run as a formula are prefixed with '. */
  toCSV(): string {
    const rows = [COLUMNS.join(',')];
    for (const e of this.list) rows.push(COLUMNS.map((k) => csvCell(e[k])).join(','));
    return `${rows.join('\r\n')}\r\n`;
  }
}

/** The volume added at the steepest rise or fall of pH (the equivalence point), or null. */
export function equivalencePoint(curve: readonly CurvePoint[]): CurvePoint | null {
  let best = -1;
  let at: CurvePoint | null = null;
  for (let i = 1; i < curve.length; i++) {
    const dv = curve[i].added_mL - curve[i - 1].added_mL;
    if (!(dv > 1e-9)) continue;
    const slope = Math.abs(curve[i].pH - curve[i - 1].pH) / dv;
    if (slope > best) {
      best = slope;
      at = { added_mL: (curve[i].added_mL + curve[i - 1].added_mL) / 2, pH: (curve[i].pH + curve[i - 1].pH) / 2 };
    }
  }
  return at;
}

function csvCell(v: unknown): string {
  if (v === undefined || v === null) return '';
  if (typeof v === 'number') return Number.isFinite(v) ? String(round(v, 6)) : '';
  let s = String(v);
  if (/^[=+\-@\t\r]/.test(s)) s = `'${s}`;
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

function round(x: number, decimals: number): number {
  const f = 10 ** decimals;
  return Math.round(x * f) / f;
}
