import { describe, expect, it } from 'vitest';
import { equivalencePoint, LabTracker, Notebook } from '../../src/lesson/index';

describe('Notebook', () => {
  it('logs drops, volumes moved and pH readings from the tracker; the titration curve follows', () => {
    const nb = new Notebook();
    const seen: string[] = [];
    const off = nb.subscribe((e) => seen.push(e.kind));
    const tr = new LabTracker({ notebook: nb });
    const rep = (t: number, v: number, pH: number) => ({ time_s: t, containers: { f: { volume_mL: v, pH, vortex: { omega: 2 } } }, totals: { spilled_mL: 0 } });
    tr.sample(rep(0, 10, 13));
    for (let i = 1; i <= 10; i++) {
      tr.drop(i, 'b', 0.5);
      tr.sample(rep(i, 10 + i * 0.5, i < 5 ? 12 : i === 5 ? 7 : 2));
    }
    off();
    expect(tr.events.drops.b).toBe(10);
    expect(tr.events.added_mL.f).toBeCloseTo(5);
    expect(tr.events.stirred_s.f).toBeCloseTo(10);
    const curve = nb.titrationCurve('f');
    expect(curve.length).toBe(11);
    expect(curve[0]).toEqual({ added_mL: 0, pH: 13 });
    expect(equivalencePoint(curve)!.added_mL).toBeCloseTo(2.25);
    expect(seen).toContain('drop');
    expect(seen).toContain('moved');
  });

  it('exports CSV (escaped, no formula injection) and JSON', () => {
    const nb = new Notebook();
    nb.add({ t_s: 1.23456, kind: 'note', detail: 'a, "quoted"\nline' });
    nb.add({ t_s: 2, kind: 'note', detail: '=HYPERLINK("x")' });
    nb.add({ t_s: 3, kind: 'pH', container: 'f', pH: 7.1, added_mL: 4 });
    const csv = nb.toCSV().split('\r\n');
    expect(csv[0]).toBe('t_s,kind,container,dropper,volume_mL,pH,added_mL,detail');
    expect(csv[1]).toBe('1.235,note,,,,,,"a, ""quoted""\nline"'.replace('\n', '\n'));
    expect(nb.toCSV()).toContain(`'=HYPERLINK`);
    expect(csv[3]).toBe('3,pH,f,,,7.1,4,');
    const j = JSON.parse(nb.toJSONText());
    expect(j.version).toBe(1);
    expect(j.entries).toHaveLength(3);
  });
});
