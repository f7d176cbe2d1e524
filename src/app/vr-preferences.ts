// The preferences inside a VR session: a small "Preferences" sign over the back
// left of the bench opens a panel above it, left of the lesson board, both canvas planes a controller ray
// points at (src/view/button-board.ts). The panel has the language (each press the next:
// automatic, 日本語, English), sound on/off and its volume (down/up by 10%), seated mode,
// self-voicing and its speech rate (down/up by 0.1), the sounds' captions, the
// bench height (down/up by 2 cm), the quality level (each press the next), reduced motion, high
// contrast, the single-key shortcuts, the HUD readouts (disabled, "set by this lesson", while a
// lesson locks them) and Close; every press writes the one preferences store, which saves it and
// which the rest of the app follows (the dialog, the sound, the VR rig, the view, the HUD and
// the desktop shortcuts after the session). Shown only while presenting.

import { Vector3 } from 'three';
import type { I18n } from '../i18n/index';
import { LAB_OFFSET } from '../lab/layout';
import { type BoardRow, ButtonBoard } from '../view/button-board';
import type { LabView } from '../view/lab-view';
import { LANGUAGES } from '../i18n/index';
import { BENCH_HEIGHT, type PreferenceKey, type PreferencesStore, QUALITY_LEVELS } from './preferences';

const BENCH_STEP_M = 0.02;
const VOLUME_STEP = 0.1;
const _v = new Vector3();

type Toggle = 'sound' | 'seatedVR' | 'selfVoicing' | 'captions' | 'reducedMotion' | 'highContrast' | 'shortcuts' | 'hudReadouts';
const TOGGLES: readonly Toggle[] = ['sound', 'seatedVR', 'selfVoicing', 'captions', 'reducedMotion', 'highContrast', 'shortcuts', 'hudReadouts'];
const RATE_STEP = 0.1;
/** the language button's cycle: automatic (null), then each language */
const LANG_CYCLE: readonly (string | null)[] = [null, ...LANGUAGES];

export class VrPreferences {
  readonly opener = new ButtonBoard('vr-preferences-opener', 0.2, 320, 96, 272);
  readonly panel = new ButtonBoard('vr-preferences', 0.46, 720, 1140);
  private presenting = false;
  isOpen = false;

  constructor(
    view: Pick<LabView, 'scene' | 'renderer'>,
    private readonly store: PreferencesStore,
    private readonly i18n: I18n,
  ) {
    const o = LAB_OFFSET;
    // a sign over the back left of the bench (above the wash bottle), the panel above it, left of the lesson board
    this.opener.mesh.position.set(o.x - 0.68, o.y + 0.27, o.z - 0.3);
    this.opener.mesh.rotation.set(-0.1, 0.3, 0);
    this.panel.mesh.position.set(o.x - 0.7, o.y + 0.7, o.z - 0.32);
    this.panel.mesh.rotation.set(-0.12, 0.3, 0);
    view.scene.add(this.opener.mesh, this.panel.mesh);
    const xr = view.renderer.xr;
    xr.addEventListener('sessionstart', () => this.show(true));
    xr.addEventListener('sessionend', () => this.show(false));
    store.subscribe(() => this.draw());
    i18n.onChange(() => this.draw());
    this.show(false);
  }

  /** The controller ray's trigger on the sign or the panel: true when it hit a button here. */
  point(origin: Vector3, dir: Vector3): boolean {
    const id = this.panel.hit(origin, dir) ?? this.opener.hit(origin, dir);
    if (!id) return false;
    this.press(id);
    return true;
  }

  press(id: string): void {
    const p = this.store.get();
    if (id === 'open') this.isOpen = !this.isOpen;
    else if (id === 'close') this.isOpen = false;
    else if (id.startsWith('toggle:')) {
      const key = id.slice(7) as Toggle;
      if (TOGGLES.includes(key) && !this.store.isLocked(key)) this.store.set({ [key]: !p[key] });
    } else if (id === 'bench:down' || id === 'bench:up') {
      const h = p.benchHeight_m + (id === 'bench:up' ? BENCH_STEP_M : -BENCH_STEP_M);
      this.store.set({ benchHeight_m: Math.round(Math.max(BENCH_HEIGHT.min, Math.min(BENCH_HEIGHT.max, h)) * 100) / 100 });
    } else if (id === 'volume:down' || id === 'volume:up') {
      if (!this.store.isLocked('volume')) {
        const v = p.volume + (id === 'volume:up' ? VOLUME_STEP : -VOLUME_STEP);
        this.store.set({ volume: Math.round(Math.max(0, Math.min(1, v)) * 10) / 10 });
      }
    } else if (id === 'rate:down' || id === 'rate:up') {
      const r = p.speechRate + (id === 'rate:up' ? RATE_STEP : -RATE_STEP);
      this.store.set({ speechRate: Math.round(Math.max(0.5, Math.min(2, r)) * 10) / 10 });
    } else if (id === 'lang') {
      if (!this.store.isLocked('lang')) this.store.set({ lang: LANG_CYCLE[(LANG_CYCLE.indexOf(p.lang) + 1) % LANG_CYCLE.length] as typeof p.lang });
    } else if (id === 'quality') this.store.set({ quality: QUALITY_LEVELS[(QUALITY_LEVELS.indexOf(p.quality) + 1) % QUALITY_LEVELS.length] });
    this.show(this.presenting);
  }

  private show(presenting: boolean): void {
    this.presenting = presenting;
    this.opener.mesh.visible = presenting;
    this.panel.mesh.visible = presenting && this.isOpen;
    this.draw();
  }

  private draw(): void {
    const t = this.i18n.t;
    const p = this.store.get();
    const locked = (k: PreferenceKey) => this.store.isLocked(k);
    const note = (k: PreferenceKey) => (locked(k) ? { note: t('prefs.locked') } : {});
    this.opener.draw({ title: '', rows: [{ label: '', buttons: [{ id: 'open', label: t('hud.button.preferences'), enabled: true, on: this.isOpen }] }] });
    const rows: BoardRow[] = [{ label: t('prefs.lang'), ...note('lang'), buttons: [{ id: 'lang', label: p.lang ? t(`lang.${p.lang}`) : t('prefs.langAuto'), enabled: !locked('lang') }] }];
    rows.push(...TOGGLES.map((k) => ({
      label: t(`prefs.${k}`),
      ...note(k),
      buttons: [{ id: `toggle:${k}`, label: t(p[k] ? 'prefs.on' : 'prefs.off'), enabled: !locked(k), on: p[k] }],
    })));
    // the volume next to the sound
    rows.splice(2, 0, {
      label: t('prefs.volume'),
      value: `${Math.round(p.volume * 100)}%`,
      ...note('volume'),
      buttons: [
        { id: 'volume:down', label: '−', enabled: !locked('volume') && p.volume > 1e-9 },
        { id: 'volume:up', label: '+', enabled: !locked('volume') && p.volume < 1 - 1e-9 },
      ],
    });
    // the speech rate under self-voicing
    rows.splice(rows.findIndex((r) => r.buttons[0]?.id === 'toggle:selfVoicing') + 1, 0, {
      label: t('prefs.speechRate'),
      value: `${p.speechRate.toFixed(1)}×`,
      ...note('speechRate'),
      buttons: [
        { id: 'rate:down', label: '−', enabled: !locked('speechRate') && p.speechRate > 0.5 + 1e-9 },
        { id: 'rate:up', label: '+', enabled: !locked('speechRate') && p.speechRate < 2 - 1e-9 },
      ],
    });
    rows.push({
      label: t('prefs.benchHeight_m'),
      value: `${Math.round(p.benchHeight_m * 100)} cm`,
      ...note('benchHeight_m'),
      buttons: [
        { id: 'bench:down', label: '−', enabled: !locked('benchHeight_m') && p.benchHeight_m > BENCH_HEIGHT.min + 1e-9 },
        { id: 'bench:up', label: '+', enabled: !locked('benchHeight_m') && p.benchHeight_m < BENCH_HEIGHT.max - 1e-9 },
      ],
    });
    rows.push({ label: t('prefs.quality'), ...note('quality'), buttons: [{ id: 'quality', label: t(`prefs.qualityLevel.${p.quality}`), enabled: !locked('quality') }] });
    rows.push({ label: '', buttons: [{ id: 'close', label: t('prefs.close'), enabled: true }] });
    this.panel.draw({ title: t('prefs.title'), rows });
  }

  /** For the test hook: open or not, what each row shows, and the buttons' scene points. */
  state(): { presenting: boolean; open: boolean; rows: { label: string; value?: string; note?: string; buttons: { id: string; label: string; enabled: boolean }[] }[]; points: Record<string, { x: number; y: number; z: number }> } {
    const points: Record<string, { x: number; y: number; z: number }> = {};
    const at = (b: ButtonBoard, id: string) => {
      const v = b.buttonPoint(id, _v);
      if (v) points[id] = { x: v.x, y: v.y, z: v.z };
    };
    at(this.opener, 'open');
    for (const r of this.panel.content?.rows ?? []) for (const b of r.buttons) at(this.panel, b.id);
    const rows = (this.panel.content?.rows ?? []).map((r) => ({ label: r.label, ...(r.value ? { value: r.value } : {}), ...(r.note ? { note: r.note } : {}), buttons: r.buttons.map((b) => ({ id: b.id, label: b.label, enabled: b.enabled })) }));
    return { presenting: this.presenting, open: this.isOpen, rows, points };
  }
}
