// A reload in the middle of a lesson restores its progress and notebook; corrupt saved data is
// set aside with a message and the lesson starts fresh.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { autosave, clearProgress, IndexedDbKV, type LabObservation, MemoryKV, restoreProgress } from '../../src/lesson/index';
import { loadLesson } from './helpers';

const obs = (containers: Record<string, Record<string, unknown>>): LabObservation => ({
  time_s: 3,
  report: { time_s: 3, containers: Object.fromEntries(Object.entries(containers).map(([k, v]) => [k, { volume_mL: 10, ...v }])), totals: { spilled_mL: 0 } },
  events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} },
});

describe('lesson autosave', () => {
  const lesson = loadLesson('04-precipitation.json');

  it('restores progress and notebook after a reload (IndexedDB)', async () => {
    const kv = new IndexedDbKV('meniscus-test-reload');
    const first = await restoreProgress(kv, lesson, { seed: 'r1' });
    expect(first.restored).toBe(false);
    const stop = autosave(kv, first.player, first.notebook, undefined, 1);
    first.player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    first.player.answer('agcl-colour', 'white');
    first.notebook.add({ t_s: 2, kind: 'pH', container: 'salt', pH: 7, added_mL: 0.5 });
    await new Promise((r) => setTimeout(r, 30));
    stop();
    await new Promise((r) => setTimeout(r, 30));
    // the page reloads: a new store object on the same database
    const again = await restoreProgress(new IndexedDbKV('meniscus-test-reload'), lesson);
    expect(again.restored).toBe(true);
    expect(again.problem).toBeNull();
    expect(again.player.state).toEqual(first.player.state);
    expect(again.player.seed).toBe('r1');
    expect(again.notebook.titrationCurve('salt')).toEqual([{ added_mL: 0.5, pH: 7 }]);
    await clearProgress(kv, lesson.id);
    expect((await restoreProgress(kv, lesson)).restored).toBe(false);
  });

  it('sets corrupt data aside with a message and starts fresh', async () => {
    const kv = new MemoryKV();
    await kv.put(`lesson:${lesson.id}:progress`, { v: 99, garbage: true });
    const r = await restoreProgress(kv, lesson);
    expect(r.restored).toBe(false);
    expect(r.problem).toBe('lesson.corruptSave');
    expect(r.player.state.stepIndex).toBe(0);
    const aside = [...kv.data.keys()].filter((k) => k.includes(':corrupt:'));
    expect(aside).toHaveLength(1);
    expect((kv.data.get(aside[0]) as { progress: unknown }).progress).toEqual({ v: 99, garbage: true });
    expect(kv.data.has(`lesson:${lesson.id}:progress`)).toBe(false);
  });

  it('reports a full quota and keeps going', async () => {
    const kv = new MemoryKV();
    kv.put = async () => {
      throw new DOMException('full', 'QuotaExceededError');
    };
    const r = await restoreProgress(kv, lesson);
    const problems: string[] = [];
    autosave(kv, r.player, r.notebook, (k) => problems.push(k));
    r.player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    await new Promise((res) => setTimeout(res, 10));
    expect(problems).toContain('lms.storageFull');
    expect(r.player.state.stepIndex).toBe(1);
  });
});
