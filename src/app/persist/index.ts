// Wires the lab autosave onto a running lab:
//   - the lab model's snapshot (LabModel.snapshot, src/lab/lab-snapshot.ts) autosaves to
//     IndexedDB (LabAutosave), and again right after a Reset;
//   - on load the last save of this bench is restored through the model (LabModel.restore);
//     the glassware is then set back on the bench upright (what each glass holds, the
//     particles and the tap come back; the poses of held objects do not, so nothing is left
//     pouring in mid-air).
// Reset itself (asking first, then LabModel.reset) is the Lab's. A lesson's lab is saved under
// the learner's scope, so another learner or seed never gets it back. The tests read its status
// through `window.meniscusAutosave`, which the lazily loaded test hook installs (src/app/test-hook.ts).

import { IndexedDbKV, type KeyValueStore } from '../../lesson/autosave';
import type { Lab } from '../lab';
import type { Notices } from '../faults/notice';
import { LabAutosave, type NoticeKind } from './lab-autosave';

export interface PersistOptions {
  notices: Notices;
  /** false: no saving and no restoring (tests, the fuzzer, a scripted replay) */
  enabled: boolean;
  /** false: save, but start from the bench as built (a scripted replay); default true */
  restore?: boolean;
  store?: KeyValueStore;
  /** the record's key (default AUTOSAVE_KEY; a lesson's is under the learner's scope) */
  key?: string;
}

export async function installPersistence(lab: Pick<Lab, 'model' | 'host' | 'restore' | 'onReset' | 'i18n'>, o: PersistOptions): Promise<LabAutosave | null> {
  const t = (k: string) => lab.i18n.t(k);
  const autosave = o.enabled
    ? new LabAutosave(o.store ?? new IndexedDbKV(), { bench: lab.model.bench, snapshot: () => lab.host.snapshot(), restore: (snap) => lab.restore(snap) }, (kind, detail) => notice(o, t, kind, detail), o.key)
    : null;
  lab.onReset = () => void autosave?.save();
  if (!autosave) return null;
  if (o.restore !== false) await autosave.load();
  autosave.start();
  return autosave;
}

function notice(o: PersistOptions, t: (k: string) => string, kind: NoticeKind, detail?: string): void {
  if (kind === null) {
    o.notices.set('autosave', null);
    return;
  }
  const key = { restored: 'faults.restored', corrupt: 'faults.autosaveCorrupt', quota: 'faults.quotaFull', error: 'faults.quotaFull' }[kind];
  o.notices.set('autosave', kind === 'error' && detail ? `${t(key)} (${detail})` : t(key));
  if (kind === 'restored') setTimeout(() => o.notices.has('autosave') && o.notices.set('autosave', null), 6000);
}
