// Wires the lab autosave and "Reset asks first" onto a running lab (issue 6 "Nothing is lost").
//   - the lab's snapshot (src/lab/lab-snapshot.ts) autosaves to IndexedDB (LabAutosave);
//   - on load the last save of this bench is restored; the glassware is then set back on the
//     bench upright (what each glass holds, the particles and the tap come back; the poses of
//     held objects do not, so nothing is left pouring in mid-air);
//   - Reset (the button, Backspace) asks in a DOM dialog, then puts the whole bench back to its
//     start: the snapshot taken when the lab was built, restored.
// `window.meniscusAutosave.status()` is a read-only view for tests.

import { IndexedDbKV, type KeyValueStore } from '../../lesson/autosave';
import { restoreLab, snapshotLab } from '../../lab/lab-snapshot';
import type { LabChemistry } from '../../lab/lab-chemistry';
import type { LiquidWorld } from '../../liquid/world';
import type { Notices } from '../faults/notice';
import { ConfirmDialog } from './ConfirmDialog';
import { type AutosaveStatus, LabAutosave, type NoticeKind } from './LabAutosave';

export interface PersistableLab {
  readonly world: LiquidWorld;
  readonly bench: { readonly chemistry: LabChemistry };
  reset(): void;
}

declare global {
  interface Window {
    meniscusAutosave?: { status(): AutosaveStatus & { enabled: boolean } };
  }
}

export interface PersistOptions {
  bench: string;
  root: HTMLElement;
  notices: Notices;
  t: (key: string) => string;
  /** false: no saving and no restoring (tests, the fuzzer); Reset still asks */
  enabled: boolean;
  store?: KeyValueStore;
}

export async function installPersistence(lab: PersistableLab, o: PersistOptions): Promise<LabAutosave | null> {
  const initial = snapshotLab(lab.world, o.bench);
  const putBack = lab.reset.bind(lab);
  const restore = (snap: unknown) => {
    restoreLab(lab.world, lab.bench.chemistry, o.bench, snap);
    putBack();
  };
  const autosave = o.enabled ? new LabAutosave(o.store ?? new IndexedDbKV(), { bench: o.bench, snapshot: () => snapshotLab(lab.world, o.bench), restore }, (kind, detail) => notice(o, kind, detail)) : null;
  // Reset asks first (the instance's reset is what the HUD button and Backspace call)
  const dialog = new ConfirmDialog(o.root);
  (lab as { reset(): void }).reset = () => {
    void dialog.ask(o.t('hud.resetConfirm'), o.t('faults.confirm'), o.t('faults.cancel')).then((ok) => {
      if (!ok) return;
      restore(initial);
      void autosave?.save();
    });
  };
  Object.defineProperty(window, 'meniscusAutosave', {
    value: Object.freeze({ status: () => ({ ...(autosave?.status ?? { saves: 0, failures: 0, lastError: null, loaded: null, setAside: null }), enabled: !!autosave }) }),
    writable: false,
    configurable: false,
  });
  if (!autosave) return null;
  await autosave.load();
  autosave.start();
  return autosave;
}

function notice(o: PersistOptions, kind: NoticeKind, detail?: string): void {
  if (kind === null) {
    o.notices.set('autosave', null);
    return;
  }
  const key = { restored: 'faults.restored', corrupt: 'faults.autosaveCorrupt', quota: 'faults.quotaFull', error: 'faults.quotaFull' }[kind];
  o.notices.set('autosave', kind === 'error' && detail ? `${o.t(key)} (${detail})` : o.t(key));
  if (kind === 'restored') setTimeout(() => o.notices.has('autosave') && o.notices.set('autosave', null), 6000);
}
