// The lesson's user interface on the live lab: the one LessonSession
// (src/lesson/lesson-session.ts) samples the lab model and checks the steps; this shows it. On
// desktop the side panel holds the lesson panel (or the lesson picker), the notebook with its
// live titration curve, and the language switcher; in VR the LessonBoard behind the bench shows
// the step and hints, and a controller ray on its buttons asks for a hint or hands in.
// "Start again" asks first, then resets in the page: the bench (LabModel.reset),
// the lesson's progress and notebook, and — through the autosaves, which save the fresh start —
// the lesson's saved state; no reload, so no old save can come back.

import { Vector3 } from 'three';
import type { I18n, Language } from '../i18n/index';
import type { Lesson, LessonPlayer, LessonSession, Notebook } from '../lesson/index';
import { LAB_OFFSET } from '../lab/layout';
import { type Mounted, mountLanguageSwitcher, mountLessonPanel, mountNotebookPanel } from '../ui/index';
import { LessonBoard } from '../view/lesson-board';
import type { Lab } from './lab';
import { applyLessonLocks } from './lesson-locks';
import { shippedLessons } from './lessons';
import { preferences } from './preferences';
import { ConfirmDialog } from './persist/confirm-dialog';

const _v = new Vector3();

export class LessonUI {
  readonly notebook: Notebook;
  readonly player: LessonPlayer | null;
  readonly lesson: Lesson | null;
  readonly board: LessonBoard | null = null;
  readonly side: HTMLElement;
  private readonly mounted: Mounted[] = [];
  private dialog: ConfirmDialog | null = null;
  private notebookPanel: Mounted | null = null;
  /** after "Start again" reset the lesson in the page (the app tells the LMS) */
  onRestart: (() => void) | null = null;

  constructor(
    private readonly lab: Pick<Lab, 'hud' | 'nameOf' | 'view' | 'xr' | 'resetNow'>,
    readonly session: LessonSession,
    private readonly i18n: I18n,
    parent: HTMLElement,
    opts: {
      onLanguage?: (l: Language) => void;
      /** the learner's seed, shown in the notebook (no LMS) */
      learnerId?: string;
      /** self-voicing: a step's check passed, and what comes next (src/app/sound/voice.ts) */
      speak?: (text: string) => void;
    } = {},
  ) {
    this.player = session.player;
    this.notebook = session.notebook;
    this.lesson = session.lesson;
    const lesson = this.lesson;
    // the preferences a lesson fixes (the HUD readouts): the dialog shows them as set by the lesson
    applyLessonLocks(preferences(), lesson);
    this.side = document.createElement('aside');
    this.side.className = lesson ? 'side-panel' : 'side-panel collapsed';
    parent.appendChild(this.side);
    lab.hud.addButton('hud.button.panel', 'panel', () => this.side.classList.toggle('collapsed'));
    const langBox = document.createElement('div');
    langBox.className = 'side-lang';
    this.side.appendChild(langBox);
    this.mounted.push(mountLanguageSwitcher(langBox, { i18n, onChange: (l) => opts.onLanguage?.(l) }));
    if (this.player) this.mounted.push(mountLessonPanel(this.side, { player: this.player, i18n, onReset: () => this.restart() }));
    else this.mountPicker();
    this.notebookPanel = mountNotebookPanel(this.side, { notebook: this.notebook, i18n, nameOf: (id) => lab.nameOf(id), fileName: `meniscus-${lesson?.id ?? 'explore'}`, ...(opts.learnerId ? { learnerId: opts.learnerId } : {}) });
    this.mounted.push(this.notebookPanel);
    i18n.onChange((l) => {
      this.player?.setLanguage(l);
      this.drawBoard();
    });
    if (this.player) {
      const board = new LessonBoard();
      board.mesh.position.set(LAB_OFFSET.x - 0.05, LAB_OFFSET.y + 0.45, LAB_OFFSET.z - 0.38);
      board.mesh.rotation.x = -0.12;
      lab.view.scene.add(board.mesh);
      // in VR only: on desktop the side panel shows the same
      board.mesh.visible = false;
      lab.view.renderer.xr.addEventListener('sessionstart', () => {
        board.mesh.visible = true;
      });
      lab.view.renderer.xr.addEventListener('sessionend', () => {
        board.mesh.visible = false;
      });
      this.board = board;
      this.player.subscribe(() => this.drawBoard());
      if (opts.speak) this.speakChecks(this.player, opts.speak);
      const before = lab.xr.pointer; // the VR preferences panel's (src/app/access.ts)
      lab.xr.pointer = (o, d) => this.point(board.hit(o, d)) || (before?.(o, d) ?? false);
      this.drawBoard();
    }
  }

  /** Each step's check as it passes, then the next step's instructions (or the questions), spoken. */
  private speakChecks(p: LessonPlayer, speak: (text: string) => void): void {
    let done = p.state.steps.filter((x) => x.done).length;
    p.subscribe(() => {
      const st = p.state;
      const now = st.steps.filter((x) => x.done).length;
      if (now > done) {
        const t = this.i18n.t;
        const step = p.currentStep;
        const next = step ? t('vr.nextStep', { instructions: step.instructions[this.i18n.language] }) : t('vr.allDone');
        speak(`${t('vr.stepDone', { n: now })} ${next}`);
      }
      done = now;
    });
  }

  /** The free bench's lesson picker: a link per shipped lesson (?lesson=<id>, same page). */
  private mountPicker(): void {
    const box = document.createElement('nav');
    box.className = 'lesson-picker';
    const render = () => {
      const h = document.createElement('h2');
      h.textContent = this.i18n.t('picker.title');
      const list = document.createElement('ul');
      for (const l of shippedLessons()) {
        const li = document.createElement('li');
        const a = document.createElement('a');
        a.href = `?lesson=${encodeURIComponent(l.id)}&lang=${this.i18n.language}`;
        a.textContent = l.data.title[this.i18n.language];
        a.dataset.lesson = l.id;
        li.appendChild(a);
        list.appendChild(li);
      }
      const p = document.createElement('p');
      p.className = 'lesson-explore';
      p.textContent = this.i18n.t('picker.explore');
      box.replaceChildren(h, p, list);
    };
    render();
    this.i18n.onChange(render);
    this.side.appendChild(box);
  }

  private point(id: string | null): boolean {
    if (!id || !this.player) return false;
    if (id.startsWith('choice:')) {
      const [, q, c] = id.split(':');
      this.player.answer(q, c);
    } else if (id === 'hint') this.player.showHint();
    else if (id === 'finish' && !this.player.state.finished) this.player.finish();
    return true;
  }

  private drawBoard(): void {
    const p = this.player;
    if (!p || !this.board) return;
    const st = p.state;
    const t = this.i18n.t;
    const step = p.currentStep;
    const tx = (x: { ja: string; en: string }) => x[this.i18n.language];
    const shown = step ? (step.hints ?? []).slice(0, st.hints[step.id] ?? 0).map(tx) : [];
    const more = !!step && (step.hints?.length ?? 0) > shown.length;
    const status = st.finished ? t(st.status === 'passed' ? 'lesson.passed' : 'lesson.failed') : t('lesson.inProgress');
    // every step done: the first open choice question can be answered by pointing; numeric ones on the desktop panel
    const open = !step && !st.finished ? p.lesson.questions.find((q) => !st.answers[q.id]?.correct && (st.answers[q.id]?.attempts ?? 0) < (q.max_attempts ?? Infinity)) : undefined;
    const choice = open?.kind === 'choice' ? open : undefined;
    const last = open ? st.answers[open.id] : undefined;
    this.board.draw({
      title: tx(p.lesson.data.title),
      step: step ? t('lesson.step', { n: st.stepIndex + 1, total: st.steps.length }) : t('lesson.allStepsDone'),
      instructions: step ? tx(step.instructions) : open ? `${tx(open.prompt)}${last && !last.correct ? ` (${t('lesson.wrong')})` : ''}${choice ? '' : ` — ${t('vr.answerOnDesktop')}`}` : '',
      hints: shown,
      progress: st.progress,
      status,
      ...(choice ? { choices: choice.choices.map((c) => ({ id: `choice:${choice.id}:${c.id}`, label: tx(c.text) })) } : {}),
      buttons: [
        { id: 'hint', label: more ? t('lesson.hint') : t('lesson.noMoreHints'), enabled: more },
        { id: 'finish', label: t('lesson.finish'), enabled: !st.finished },
      ],
    });
  }

  private restart(): void {
    // Asks in the page (as the bench's Reset does), never with a blocking window.confirm.
    this.dialog ??= new ConfirmDialog(this.side.parentElement ?? document.body);
    const t = this.i18n.t;
    void this.dialog.ask(t('lesson.resetConfirm'), t('faults.confirm'), t('faults.cancel')).then((ok) => {
      if (ok) this.restartNow();
    });
  }

  /** Starts the lesson again in the page: bench, progress, notebook; then the app's hook. */
  restartNow(): void {
    this.lab.resetNow();
    this.session.restart();
    this.notebookPanel?.update();
    this.drawBoard();
    this.onRestart?.();
  }

  /** For the test hook: what the VR board shows, and a button's scene point. */
  boardState(): { content: unknown; points: Record<string, { x: number; y: number; z: number }> } | null {
    const b = this.board;
    if (!b?.content) return null;
    const points: Record<string, { x: number; y: number; z: number }> = {};
    for (const id of [...(b.content.choices ?? []).map((c) => c.id), ...b.content.buttons.map((x) => x.id)]) {
      const v = b.buttonPoint(id, _v);
      if (v) points[id] = { x: v.x, y: v.y, z: v.z };
    }
    return { content: JSON.parse(JSON.stringify(b.content)), points };
  }
}
