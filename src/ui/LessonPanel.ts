// The lesson side panel (issue 6): title, introduction, the current step and its hints,
// progress, the questions with their feedback, the score and pass/fail. It follows the
// LessonPlayer and the I18n by subscription and redraws itself; the app mounts it beside the
// canvas with `mountLessonPanel(parent, { player, i18n })`.

import type { I18n } from '../i18n/index';
import type { LessonPlayer } from '../lesson/LessonPlayer';
import type { QuestionData } from '../lesson/schema';
import { button, el, type Mounted } from './dom';

export interface LessonPanelOptions {
  player: LessonPlayer;
  i18n: I18n;
  /** called when the learner asks to start again (the app confirms and resets) */
  onReset?: () => void;
}

export function mountLessonPanel(parent: HTMLElement, opts: LessonPanelOptions): Mounted {
  const { player, i18n } = opts;
  const root = el('section', 'lesson-panel');
  root.setAttribute('aria-live', 'polite');
  parent.appendChild(root);
  const typed = new Map<string, string>();
  const feedback = new Map<string, boolean>();

  const render = () => {
    const st = player.state;
    const lesson = player.lesson;
    const t = i18n.t;
    const tx = (x: { ja: string; en: string }) => x[i18n.language];
    root.replaceChildren();
    root.append(el('h2', 'lesson-title', tx(lesson.data.title)), el('p', 'lesson-intro', tx(lesson.data.introduction)));

    const prog = el('progress', 'lesson-progress');
    prog.max = 1;
    prog.value = st.progress;
    prog.setAttribute('aria-label', t('lesson.progress'));
    root.append(prog);

    if (st.mode === 'explore') root.append(el('p', 'lesson-explore', t('lesson.explore')));
    else {
      const step = player.currentStep;
      const box = el('div', 'lesson-step');
      if (step) {
        box.append(el('h3', 'lesson-step-number', t('lesson.step', { n: st.stepIndex + 1, total: st.steps.length })), el('p', 'lesson-instructions', tx(step.instructions)));
        const hints = (step.hints ?? []).slice(0, st.hints[step.id] ?? 0);
        const list = el('ul', 'lesson-hints');
        for (const h of hints) list.append(el('li', '', tx(h)));
        box.append(list);
        const more = (step.hints?.length ?? 0) > hints.length;
        const hb = button('lesson-hint', more ? t('lesson.hint') : t('lesson.noMoreHints'), () => player.showHint());
        hb.disabled = !more;
        box.append(hb);
      } else box.append(el('h3', 'lesson-step-number', t('lesson.allStepsDone')));
      root.append(box);
    }

    if (lesson.questions.length > 0) {
      root.append(el('h3', 'lesson-questions-title', t('lesson.questions')));
      for (const q of lesson.questions) root.append(questionBox(q));
    }

    const status = st.status === 'passed' ? t('lesson.passed') : st.status === 'failed' ? t('lesson.failed') : t('lesson.inProgress');
    const foot = el('div', 'lesson-footer');
    foot.append(el('span', `lesson-status lesson-${st.status}`, status), el('span', 'lesson-score', t('lesson.score', { raw: fmt(st.score.raw), max: fmt(st.score.max) })));
    if (!st.finished) foot.append(button('lesson-finish', t('lesson.finish'), () => player.finish()));
    if (opts.onReset) foot.append(button('lesson-reset', t('lesson.reset'), () => opts.onReset?.()));
    root.append(foot);
  };

  const questionBox = (q: QuestionData): HTMLElement => {
    const t = i18n.t;
    const st = player.state;
    const rec = st.answers[q.id];
    const box = el('div', 'lesson-question');
    box.dataset.question = q.id;
    box.append(el('p', 'lesson-prompt', q.prompt[i18n.language]));
    const exhausted = !!rec && !rec.correct && rec.attempts >= (q.max_attempts ?? Infinity);
    const locked = st.finished || !!rec?.correct || exhausted;
    let read: () => string | null;
    if (q.kind === 'numeric') {
      const input = el('input', 'lesson-input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.value = typed.get(q.id) ?? (rec ? String(rec.value) : '');
      input.disabled = locked;
      input.setAttribute('aria-label', q.prompt[i18n.language]);
      input.addEventListener('input', () => typed.set(q.id, input.value));
      box.append(input, el('span', 'lesson-units', t('lesson.units', { units: q.units })));
      read = () => input.value;
    } else {
      const group = el('div', 'lesson-choices');
      group.setAttribute('role', 'radiogroup');
      for (const c of q.choices) {
        const label = el('label', 'lesson-choice');
        const r = el('input');
        r.type = 'radio';
        r.name = `q-${q.id}`;
        r.value = c.id;
        r.disabled = locked;
        r.checked = (typed.get(q.id) ?? rec?.value) === c.id;
        r.addEventListener('change', () => typed.set(q.id, c.id));
        label.append(r, el('span', '', c.text[i18n.language]));
        group.append(label);
      }
      box.append(group);
      read = () => typed.get(q.id) ?? null;
    }
    const submit = button('lesson-answer', t('lesson.answer'), () => {
      const v = read();
      if (v === null || v === '') return;
      feedback.set(q.id, player.answer(q.id, v));
      typed.delete(q.id);
      render();
    });
    submit.disabled = locked;
    box.append(submit);
    if (rec) {
      const left = (q.max_attempts ?? Infinity) - rec.attempts;
      const msg = rec.correct ? t('lesson.correct') : exhausted ? t('lesson.noAttemptsLeft') : Number.isFinite(left) ? `${t('lesson.wrong')} (${t('lesson.attemptsLeft', { n: left })})` : t('lesson.wrong');
      box.append(el('p', `lesson-feedback ${rec.correct ? 'correct' : 'wrong'}`, msg));
    }
    return box;
  };

  const offPlayer = player.subscribe(() => render());
  const offLang = i18n.onChange(() => render());
  return {
    root,
    update: render,
    destroy() {
      offPlayer();
      offLang();
      root.remove();
    },
  };
}

function fmt(x: number): string {
  return String(Math.round(x * 100) / 100);
}
