// The preferences dialog: one modal <dialog> (focus kept inside, Escape closes)
// with the language, sound on/off and its volume, reduced motion, high-contrast outlines,
// the single-key shortcuts, the HUD readouts (disabled while a lesson locks them), seated VR
// and the bench height, self-voicing in VR and its speech rate, the sounds' captions in VR, and the quality level. Every control writes straight into the
// preferences store (src/app/preferences.ts), which validates and saves it.

import type { I18n } from '../i18n/index';
import { button, el, type Mounted } from './dom';

export interface PreferencesDialog extends Mounted {
  open(): void;
  close(): void;
  readonly isOpen: boolean;
}

type PreferenceKey = 'lang' | 'sound' | 'volume' | 'reducedMotion' | 'highContrast' | 'shortcuts' | 'hudReadouts' | 'seatedVR' | 'selfVoicing' | 'speechRate' | 'captions' | 'benchHeight_m' | 'quality';
type Preferences = Record<PreferenceKey, unknown>;

/** The store's shape as the dialog uses it (the app's PreferencesStore). */
export interface PreferencesLike {
  get(): Readonly<Preferences>;
  set(patch: Partial<Preferences>): unknown;
  isLocked(key: PreferenceKey): boolean;
  subscribe(fn: () => void): () => void;
}

export interface PreferencesDialogOptions {
  i18n: I18n;
  store: PreferencesLike;
  languages: readonly string[];
  qualityLevels: readonly string[];
  benchHeight: { min: number; max: number };
}

type Row = { key: PreferenceKey; label: HTMLElement; input: HTMLInputElement | HTMLSelectElement; note?: HTMLElement };

export function mountPreferencesDialog(parent: HTMLElement, opts: PreferencesDialogOptions): PreferencesDialog {
  const { i18n, store } = opts;
  const dialog = el('dialog', 'prefs-dialog');
  dialog.id = 'preferences-dialog';
  const title = el('h2', 'prefs-title');
  title.id = 'prefs-title';
  dialog.setAttribute('aria-labelledby', title.id);
  const form = el('div', 'prefs-form');
  const close = button('prefs-close', '', () => dialog.close());
  dialog.append(title, form, close);
  parent.appendChild(dialog);
  const rows: Row[] = [];
  let opener: HTMLElement | null = null;

  const row = (key: PreferenceKey, input: HTMLInputElement | HTMLSelectElement, read: () => unknown): Row => {
    const id = `pref-${key}`;
    input.id = id;
    const label = el('label', 'prefs-label');
    label.htmlFor = id;
    const line = el('div', `prefs-row prefs-${input instanceof HTMLInputElement ? input.type : 'select'}`);
    const note = el('span', 'prefs-note');
    note.id = `${id}-note`;
    if (input instanceof HTMLInputElement && input.type === 'checkbox') line.append(input, label, note);
    else line.append(label, input, note);
    form.append(line);
    input.addEventListener('change', () => {
      try {
        store.set({ [key]: read() });
      } catch {
        render(); // a value the store refuses: show what it holds
      }
    });
    const r = { key, label, input, note };
    rows.push(r);
    return r;
  };
  const check = (key: PreferenceKey) => {
    const i = el('input');
    i.type = 'checkbox';
    row(key, i, () => i.checked);
  };
  const select = (key: PreferenceKey, values: readonly string[], parse: (v: string) => unknown = (v) => v) => {
    const s = el('select');
    for (const v of values) {
      const o = el('option');
      o.value = v;
      s.append(o);
    }
    row(key, s, () => parse(s.value));
  };
  const range = (key: PreferenceKey, min: number, max: number, step: number) => {
    const i = el('input');
    i.type = 'range';
    i.min = String(min);
    i.max = String(max);
    i.step = String(step);
    row(key, i, () => Number(i.value));
  };
  select('lang', ['', ...opts.languages], (v) => (v === '' ? null : v));
  check('sound');
  range('volume', 0, 1, 0.05);
  check('reducedMotion');
  check('highContrast');
  check('shortcuts');
  check('hudReadouts');
  check('seatedVR');
  check('selfVoicing');
  range('speechRate', 0.5, 2, 0.1);
  check('captions');
  range('benchHeight_m', opts.benchHeight.min, opts.benchHeight.max, 0.01);
  select('quality', opts.qualityLevels);

  const render = () => {
    const t = i18n.t;
    const p = store.get();
    title.textContent = t('prefs.title');
    close.textContent = t('prefs.close');
    for (const r of rows) {
      r.label.textContent = t(`prefs.${r.key}`);
      const v = p[r.key];
      const input = r.input;
      if (input instanceof HTMLSelectElement) {
        for (const o of Array.from(input.options)) o.textContent = r.key === 'lang' ? t(o.value ? `lang.${o.value}` : 'prefs.langAuto') : t(`prefs.qualityLevel.${o.value}`);
        input.value = v === null ? '' : String(v);
      } else if (input.type === 'checkbox') input.checked = v === true;
      else {
        input.value = String(v);
        input.setAttribute('aria-valuetext', valueText(r.key, Number(v)));
      }
      const locked = store.isLocked(r.key);
      input.disabled = locked;
      if (r.note) {
        r.note.textContent = locked ? t('prefs.locked') : r.key === 'volume' || r.key === 'benchHeight_m' || r.key === 'speechRate' ? (input.getAttribute('aria-valuetext') ?? '') : '';
        if (locked) input.setAttribute('aria-describedby', r.note.id);
        else input.removeAttribute('aria-describedby');
      }
    }
  };
  const offStore = store.subscribe(render);
  const offLang = i18n.onChange(render);
  // Escape always closes it (the browser's own cancel can be held back after repeated opens)
  dialog.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    dialog.close();
  });
  dialog.addEventListener('close', () => {
    opener?.focus();
    opener = null;
  });
  render();
  return {
    root: dialog,
    update: render,
    open() {
      render();
      opener = document.activeElement instanceof HTMLElement ? document.activeElement : null;
      if (!dialog.open) dialog.showModal();
    },
    close() {
      dialog.close();
    },
    get isOpen() {
      return dialog.open;
    },
    destroy() {
      offStore();
      offLang();
      dialog.remove();
    },
  };
}

/** A range's value in words: the volume in %, the speech rate as a factor, the bench height in cm. */
function valueText(key: PreferenceKey, v: number): string {
  if (key === 'volume') return `${Math.round(v * 100)} %`;
  if (key === 'speechRate') return `${v.toFixed(1)}×`;
  return `${Math.round(v * 100)} cm`;
}
