// The burette's and the pipette's inputs as model state: the recorder logs them
// (action-log ops 7 and 8), a snapshot keeps an open stopcock and its hanging drop, and a restore
// goes on from there exactly as the uninterrupted run does; reset closes the stopcock.
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { runOf } from '../lab/helpers';

const file = () => ({
  containers: [
    { id: 'bur', preset: 'burette-50', position_mm: [0, 220, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: 40 } },
    { id: 'flask', preset: 'erlenmeyer-250', position_mm: [0, 0, 0] },
    { id: 'pip', preset: 'pipette-10', position_mm: [-120, 0, 60] },
  ],
});

describe('burette and pipette state', () => {
  it('the recorder logs setStopcock as op 7 and setSuction as op 8', () => {
    const run = runOf(file());
    const rec = new ActionRecorder(run.model, null, 'manual');
    run.model.setStopcock('bur', 0.25);
    run.model.setSuction('pip', 'release');
    run.step();
    const d = rec.data();
    const ops = d.frames.flatMap((f) => f.slice(1) as (number | null)[][]);
    expect(ops).toContainEqual([7, d.objects.indexOf('bur'), 0.25]);
    expect(ops).toContainEqual([8, d.objects.indexOf('pip'), 3]);
    expect(run.model.setSuction('bur', 'draw')).toBe(false);
  });

  it('a snapshot keeps the open stopcock and its hanging drop; restored, it goes on as the uninterrupted run', () => {
    const a = runOf(file());
    a.model.setStopcock('bur', 0.05);
    a.runUntil(1.3);
    const snap = a.model.snapshot();
    expect(snap.stopcocks?.bur.open).toBe(0.05);
    a.runUntil(4);
    const b = runOf(file());
    b.model.restore(structuredClone(snap));
    expect(b.model.burettes.get('bur')!.pendant).toBe(snap.stopcocks!.bur.pendant);
    b.runUntil(4);
    expect(b.world.container('bur').volume).toBe(a.world.container('bur').volume);
    expect(b.model.burettes.get('bur')!.drops).toBe(a.model.burettes.get('bur')!.drops);
    b.model.reset();
    expect(b.model.burettes.get('bur')!.open).toBe(0);
  });
});
