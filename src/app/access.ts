// Accessibility on the running lab, wired in one place: the bench's parallel DOM
// (src/ui/bench-list.ts) with the keyboard input behind it (src/input/keyboard-input.ts), the
// focus ring on the 3-D object, the polite live region fed by the ReportWatcher (what the
// report says changed) and by each drop, the scene summary on demand (the Describe button),
// the preferences dialog and its effects (shortcuts, HUD readouts, high contrast, reduced
// motion — in the page and in the 3-D view, src/app/view-prefs.ts — the language), the same
// preferences in VR (src/app/vr-preferences.ts), the sound, and self-voicing in VR (src/app/sound/voice.ts:
// the live region's words spoken, and what a controller's ray points at on A or X), and the
// sounds' captions in VR (src/app/sound/captions.ts, drawn by src/view/caption-board.ts). Everything reads the model's report and writes only
// through its inputs (via Grabbables and the lab's actions). It sees the running lab only through
// LabPorts (src/app/lab-ports.ts) and the preferences store it is handed by the composition root.

import type { Grabbable } from '../input/grabbables';
import { KeyboardInput } from '../input/keyboard-input';
import type { ApparatusKeys } from '../input/apparatus/kind';
import { colourWords } from '../ui/colour-names';
import { LANGUAGES } from '../i18n/index';
import { SINK } from '../lab/layout';
import type { LabReport } from '../lab/report';
import type { PreferencesStore } from './preferences';
import { type BenchList, mountBenchList } from '../ui/bench-list';
import { containerContents, containerState, ReportWatcher } from '../ui/describe';
import { type FocusRing, mountFocusRing } from '../ui/focus-ring';
import { type LiveRegion, mountLiveRegion } from '../ui/live-region';
import { mountPreferencesDialog, type PreferencesDialog } from '../ui/preferences-dialog';
import type { AccessPart, LabPorts } from './lab-ports';
import { clientPoint } from './object-points';
import { BENCH_HEIGHT, QUALITY_LEVELS } from './preferences';
import { LabSound } from './sound/lab-sound';
import { Voice } from './sound/voice';
import { isSoundKind } from './sound/captions';
import { CaptionBoard } from '../view/caption-board';
import { ViewPrefs } from './view-prefs';
import { VrPreferences } from './vr-preferences';

/** where the app keeps the language it starts in (src/app/lab-app.ts, after ?lang and the LMS's) */
const START_LANGUAGE_KEY = 'meniscus.lang';

/** The preferences' language is the one the next start picks (null, "Automatic": the URL, the LMS or the browser's). */
function keepStartLanguage(lang: string | null): void {
  try {
    if (lang) localStorage.setItem(START_LANGUAGE_KEY, lang);
    else localStorage.removeItem(START_LANGUAGE_KEY);
  } catch {
    // storage blocked: the choice lasts for this page
  }
}

/** how often the report is read for the live region and the labels, s (wall clock) */
const DESCRIBE_EVERY_S = 0.25;

export class Access implements AccessPart {
  readonly keyboard: KeyboardInput;
  /** the kinds of apparatus' own keys (the instruments' P, K, M, U, G; src/input/apparatus) */
  private readonly kindKeys: Required<ApparatusKeys>;
  readonly live: LiveRegion;
  readonly bench: BenchList;
  readonly prefsDialog: PreferencesDialog;
  readonly sound: LabSound;
  /** the lab's own speech in VR */
  readonly voice: Voice;
  /** the sounds heard now, in words, in VR */
  readonly captionBoard = new CaptionBoard();
  /** reduced motion and high contrast in the 3-D view */
  readonly viewPrefs: ViewPrefs;
  /** the preferences inside a VR session: a sign on the bench and its panel */
  readonly vrPrefs: VrPreferences;
  private readonly ring: FocusRing;
  private readonly watcher: ReportWatcher;
  private since = 0;
  private report: LabReport | null = null;
  private readonly drops = new Map<string, { n: number; mL: number }>();
  /** each burette's stopcock as last seen (a turn ticks) */
  private readonly stopcocks = new Map<string, number>();

  constructor(
    private readonly lab: LabPorts,
    root: HTMLElement,
    private readonly prefs: PreferencesStore,
  ) {
    const t = lab.i18n.t;
    this.voice = new Voice(prefs, () => lab.i18n.language, () => lab.view.renderer.xr.isPresenting);
    this.live = mountLiveRegion(root, { onSaid: (text) => this.voice.say(text), fullStop: () => t('a11y.fullStop') });
    this.ring = mountFocusRing(root);
    this.watcher = new ReportWatcher(t, (id) => lab.nameOf(id));
    const sink = { x: (SINK.min[0] + SINK.max[0]) / 2, z: (SINK.min[2] + SINK.max[2]) / 2 };
    this.kindKeys = lab.apparatus.keys({
      say: (text, key) => this.live.say(text, key),
      t,
      nameOf: (id) => lab.nameOf(id),
      isGlass: (id) => lab.world.hasContainer(id),
      colourWords: (hex) => colourWords(hex, t),
      settled: () => lab.host.settled(),
    });
    this.keyboard = new KeyboardInput(lab.grabbables, () => lab.openings(), sink, {
      drop: (id) => lab.model.drop(id),
      squeeze: (id, on) => void lab.model.setSqueezing(id, on),
      say: (text, key) => this.live.say(text, key),
      t,
      nameOf: (id) => lab.nameOf(id),
      ...this.kindKeys.keyboard,
    });
    const order = [...lab.grabbables.all()].sort((a, b) => a.restPosition.x - b.restPosition.x || a.restPosition.z - b.restPosition.z).map((g) => g.id);
    this.bench = mountBenchList(root, {
      i18n: lab.i18n,
      items: order,
      label: (id) => this.label(id),
      onKey: (id, e, down) => {
        if (down && !e.repeat && (e.key === 'i' || e.key === 'I') && !e.ctrlKey && !e.altKey && !e.metaKey) {
          this.live.say(this.label(id), 'describe');
          return true;
        }
        if (down && this.keyboard.held === null && this.kindKeys.key(id, e)) return true;
        if (down && this.keyboard.held === null && (e.key === 'Enter' || e.key === ' ')) lab.desktop.release();
        return this.keyboard.key(id, e, down);
      },
      onFocus: () => undefined,
    });
    lab.host.onDrop((_t, id, mL) => {
      const d = this.drops.get(id) ?? { n: 0, mL: 0 };
      d.n++;
      d.mL += mL;
      this.drops.set(id, d);
      this.live.say(t('a11y.drop', { name: lab.nameOf(id), n: d.n, total: d.mL.toFixed(2) }), `drop:${id}`);
      this.sound.drop();
    });
    lab.hud.addButton('hud.button.describe', 'describe', () => this.live.say(this.summary(), 'summary'));
    this.prefsDialog = mountPreferencesDialog(root, {
      i18n: lab.i18n,
      store: this.prefs,
      languages: LANGUAGES,
      qualityLevels: QUALITY_LEVELS,
      benchHeight: BENCH_HEIGHT,
    });
    lab.hud.addButton('hud.button.preferences', 'preferences', () => this.prefsDialog.open());
    this.sound = new LabSound(this.prefs);
    // the sounds' captions ride in front of the eyes in VR
    lab.view.camera.add(this.captionBoard.mesh);
    this.viewPrefs = new ViewPrefs(lab.view, this.prefs);
    this.vrPrefs = new VrPreferences(lab.view, this.prefs, lab.i18n);
    // the controller ray's trigger: the preferences first; the lesson board chains after (LessonUI)
    lab.xr.pointer = (o, d) => this.vrPrefs.point(o, d);
    // self-voicing: A or X says what the ray points at (or what the hand holds), B or Y stops or says it again
    lab.xr.onButton = (button, pointed, held) => {
      if (!this.voice.active) return;
      if (button === 'secondary') {
        if (this.voice.speaking) this.voice.stop();
        else this.voice.repeat();
        return;
      }
      const id = held ?? pointed;
      this.voice.sayNow(id ? this.spoken(id) : t('vr.nothingPointed') + this.summary());
    };
    const xr = lab.view.renderer.xr;
    xr.addEventListener('sessionstart', () => this.voice.say(t('vr.voicingOn')));
    xr.addEventListener('sessionend', () => this.voice.stop());
    const apply = () => {
      const p = this.prefs.get();
      lab.desktop.shortcuts = p.shortcuts;
      lab.hud.readouts = p.hudReadouts;
      document.documentElement.classList.toggle('high-contrast', p.highContrast);
      document.documentElement.classList.toggle('reduced-motion', p.reducedMotion);
    };
    this.prefs.subscribe((p, before) => {
      apply();
      if (p.selfVoicing && !before.selfVoicing) this.voice.say(t('vr.voicingOn'));
      // a language chosen in the dialog applies now; at start-up ?lang, the LMS or the saved choice decide (labApp)
      if (p.lang !== before.lang && p.lang && p.lang !== lab.i18n.language) void lab.i18n.setLanguage(p.lang);
      if (p.lang !== before.lang) keepStartLanguage(p.lang);
    });
    lab.i18n.onChange((l) => {
      const chosen = this.prefs.get().lang;
      if (chosen !== null && chosen !== l) this.prefs.set({ lang: l });
    });
    apply();
  }

  /** An object's label and state, from the latest report. */
  label(id: string): string {
    const g = this.lab.grabbables.get(id);
    if (!g) return id;
    const t = this.lab.i18n.t;
    const c = this.report?.containers[id];
    let s = c ? containerState(g.name, c, t) : g.name;
    // what the kinds of apparatus say of it: a funnel's seat, a solid's place and melt, a stopcock (src/ui/apparatus)
    for (const k of this.lab.apparatus.state(id, this.report)) s += t('a11y.separator') + k;
    const under = this.lab.apparatus.saysWhatIsUnder(id);
    if (this.keyboard.held === g) {
      s += t('a11y.separator') + t('a11y.heldState', { where: this.keyboard.whereWords() });
      // held over a glass: what that glass holds, so the learner hears it change drop by drop
      const target = this.keyboard.place().target;
      const tc = target && g.kind !== 'container' ? this.report?.containers[target.id] : undefined;
      if (tc) s += t('a11y.targetHolds', { state: containerContents(tc, t) });
    }
    else if (g.held) s += t('a11y.separator') + t('a11y.heldElsewhere');
    else if (g.hovering || g.kind === 'rod' || under) {
      const over = this.overOf(g);
      if (over) s += t('a11y.separator') + t('a11y.over', { target: this.lab.nameOf(over) });
      // a burette on its stand: what the flask under it holds, so the learner hears the end point come
      const tc = over && under ? this.report?.containers[over] : undefined;
      if (tc) s += t('a11y.targetHolds', { state: containerContents(tc, t) });
    }
    return s;
  }

  /** An object as self-voicing says it: its label and state, then what can be done with it. */
  private spoken(id: string): string {
    const g = this.lab.grabbables.get(id);
    const label = this.label(id);
    return g ? `${label}${this.lab.i18n.t('a11y.separator')}${this.lab.i18n.t(`vr.hint.${g.kind}`)}` : label;
  }

  private overOf(g: Grabbable): string | null {
    for (const o of this.lab.openings()) if (o.id !== g.id && Math.hypot(g.position.x - o.x, g.position.z - o.z) < o.innerRadius + 0.01) return o.id;
    return null;
  }

  /** The scene summary: what is where, left to right, and what each glass holds; the tap. */
  summary(): string {
    const t = this.lab.i18n.t;
    this.report = this.lab.model.report();
    const items = [...this.lab.grabbables.all()].sort((a, b) => a.position.x - b.position.x || a.position.z - b.position.z).map((g) => this.label(g.id));
    return [t('a11y.summaryIntro', { n: items.length }), items.join('; '), ...this.lab.apparatus.summary(this.report)].join(' ');
  }

  /** Per frame: the keyboard's pose, the focus ring, and every DESCRIBE_EVERY_S the report's changes. */
  frame(dt: number, realDt: number): void {
    this.keyboard.update(dt);
    for (const [id, b] of this.lab.model.burettes) {
      if (this.stopcocks.has(id) && this.stopcocks.get(id) !== b.open) this.sound.stopcock();
      this.stopcocks.set(id, b.open);
    }
    const id = this.keyboard.held?.id ?? this.bench.focused;
    this.viewPrefs.frame(this.lab.heldId() ?? id);
    const g = id ? this.lab.grabbables.get(id) : undefined;
    if (g) {
      const h = g.kind === 'container' ? g.grabHeight / 0.6 : g.kind === 'rod' ? 0.25 : g.grabHeight * 1.6;
      const bottom = clientPoint(this.lab.grabbables, this.lab.view, g.id, 0);
      const top = clientPoint(this.lab.grabbables, this.lab.view, g.id, h);
      if (bottom && top) this.ring.place(bottom, top);
    } else this.ring.hide();
    this.caption();
    this.since += realDt;
    if (this.since < DESCRIBE_EVERY_S) return;
    this.since = 0;
    const r = this.lab.model.report();
    if (this.report && r.time_s < this.report.time_s) this.drops.clear();
    this.report = r;
    for (const m of this.watcher.update(r)) this.live.say(m.text, m.key);
    this.sound.follow(r);
    for (const k of this.lab.apparatus.sounds()) if (isSoundKind(k)) this.sound.captions.heard(k);
    this.bench.update();
  }

  /** The caption strip in VR: the sounds heard now, in words, when captions are on. */
  private caption(): void {
    const presenting = this.lab.view.renderer.xr.isPresenting;
    if (!presenting && !this.captionBoard.mesh.visible) return;
    const t = this.lab.i18n.t;
    const words = this.sound.captions.current().map((k) => t('caption.bracket', { sound: t(`caption.${k}`) }));
    this.captionBoard.show(words.join(' '), presenting && this.prefs.get().captions);
  }

  /** What the keyboard holds or the bench list has focused (for the HUD readout). */
  get focusedId(): string | null {
    return this.keyboard.held?.id ?? this.bench.focused;
  }

  setDown(): void {
    this.keyboard.setDown();
  }

  release(): void {
    this.keyboard.release();
  }
}
