// The lesson side panel: title, introduction, the current step and its hints,
// progress, the questions with their feedback, the score and pass/fail, and the keyboard's
// keys. It follows the LessonPlayer and the I18n by subscription and updates in place
//: the elements are made once and only their text and states change, so keyboard
// focus, a half-typed answer and a screen reader's position survive a step change. The step
// box and each answer's feedback are polite live regions. The app mounts it beside the canvas
// with `mountLessonPanel(parent, { player, i18n })`.

import type { I18n } from '../i18n/index';
import type { LessonPlayer } from '../lesson/lesson-player';
import type { QuestionData } from '../lesson/schema';
import { button, el, type Mounted } from './dom';
import { keyList } from './key-list';

export interface LessonPanelOptions {
  player: LessonPlayer;
  i18n: I18n;
  /** called when the learner asks to start again (the app confirms and resets) */
  onReset?: () => void;
}

function setText(e: HTMLElement, text: string): void {
  if (e.textContent !== text) e.textContent = text;
}

export function mountLessonPanel(parent: HTMLElement, opts: LessonPanelOptions): Mounted {
  const { player, i18n } = opts;
  const lesson = player.lesson;
  const tx = (x: { ja: string; en: string }) => x[i18n.language];
  const root = el('section', 'lesson-panel');
  parent.appendChild(root);
  const typed = new Map<string, string>();

  const title = el('h2', 'lesson-title');
  const intro = el('p', 'lesson-intro');
  const prog = el('progress', 'lesson-progress');
  prog.max = 1;
  const explore = el('p', 'lesson-explore');
  const stepBox = el('div', 'lesson-step');
  stepBox.setAttribute('aria-live', 'polite');
  const stepNumber = el('h3', 'lesson-step-number');
  const instructions = el('p', 'lesson-instructions');
  const hints = el('ul', 'lesson-hints');
  const hintButton = button('lesson-hint', '', () => player.showHint());
  stepBox.append(stepNumber, instructions, hints, hintButton);
  root.append(title, intro, prog, explore, stepBox);

  const questionsTitle = el('h3', 'lesson-questions-title');
  const questions = lesson.questions.map((q) => questionBox(q));
  if (questions.length) root.append(questionsTitle, ...questions.map((x) => x.box));

  const foot = el('div', 'lesson-footer');
  const status = el('span', 'lesson-status');
  status.tabIndex = -1;
  const score = el('span', 'lesson-score');
  const finish = button('lesson-finish', '', () => player.finish());
  foot.append(status, score, finish);
  const reset = opts.onReset ? button('lesson-reset', '', () => opts.onReset?.()) : null;
  if (reset) foot.append(reset);
  root.append(foot);

  const keys = el('details', 'lesson-keys');
  const keysSummary = el('summary');
  keys.append(keysSummary);
  root.append(keys);

  function questionBox(q: QuestionData): { box: HTMLElement; render: () => void } {
    const box = el('div', 'lesson-question');
    box.dataset.question = q.id;
    const prompt = el('p', 'lesson-prompt');
    prompt.id = `lesson-prompt-${q.id}`;
    box.append(prompt);
    const feedback = el('p', 'lesson-feedback');
    feedback.setAttribute('role', 'status');
    feedback.tabIndex = -1;
    let read: () => string | null;
    let setLocked: (locked: boolean) => void;
    let renderInput: () => void;
    if (q.kind === 'numeric') {
      const input = el('input', 'lesson-input');
      input.type = 'text';
      input.inputMode = 'decimal';
      input.autocomplete = 'off';
      input.setAttribute('aria-labelledby', prompt.id);
      input.addEventListener('input', () => typed.set(q.id, input.value));
      const units = el('span', 'lesson-units');
      box.append(input, units);
      read = () => input.value;
      setLocked = (l) => {
        input.disabled = l;
      };
      renderInput = () => {
        const rec = player.state.answers[q.id];
        const want = typed.get(q.id) ?? (rec ? String(rec.value) : '');
        if (document.activeElement !== input && input.value !== want) input.value = want;
        setText(units, i18n.t('lesson.units', { units: q.units }));
      };
    } else {
      const group = el('div', 'lesson-choices');
      group.setAttribute('role', 'radiogroup');
      group.setAttribute('aria-labelledby', prompt.id);
      const radios = q.choices.map((c) => {
        const label = el('label', 'lesson-choice');
        const r = el('input');
        r.type = 'radio';
        r.name = `q-${q.id}`;
        r.value = c.id;
        r.addEventListener('change', () => typed.set(q.id, c.id));
        const text = el('span');
        label.append(r, text);
        group.append(label);
        return { r, text, c };
      });
      box.append(group);
      read = () => typed.get(q.id) ?? null;
      setLocked = (l) => {
        for (const x of radios) x.r.disabled = l;
      };
      renderInput = () => {
        const rec = player.state.answers[q.id];
        const chosen = typed.get(q.id) ?? rec?.value;
        for (const x of radios) {
          x.r.checked = chosen === x.c.id;
          setText(x.text, x.c.text[i18n.language]);
        }
      };
    }
    const submit = button('lesson-answer', '', () => {
      const v = read();
      if (v === null || v === '') return;
      player.answer(q.id, v);
      typed.delete(q.id);
      render();
    });
    box.append(submit, feedback);
    const renderBox = () => {
      const t = i18n.t;
      const st = player.state;
      const rec = st.answers[q.id];
      setText(prompt, q.prompt[i18n.language]);
      const exhausted = !!rec && !rec.correct && rec.attempts >= (q.max_attempts ?? Infinity);
      const locked = st.finished || !!rec?.correct || exhausted;
      // a control about to be disabled would drop focus to the page: it moves to the feedback
      const hadFocus = locked && box.contains(document.activeElement) && document.activeElement !== feedback;
      setLocked(locked);
      renderInput();
      setText(submit, t('lesson.answer'));
      submit.disabled = locked;
      let msg = '';
      if (rec) {
        const left = (q.max_attempts ?? Infinity) - rec.attempts;
        msg = rec.correct ? t('lesson.correct') : exhausted ? t('lesson.noAttemptsLeft') : Number.isFinite(left) ? `${t('lesson.wrong')} (${t('lesson.attemptsLeft', { n: left })})` : t('lesson.wrong');
      }
      feedback.className = `lesson-feedback${rec ? (rec.correct ? ' correct' : ' wrong') : ''}`;
      feedback.hidden = !rec;
      setText(feedback, msg);
      if (hadFocus && rec) feedback.focus();
    };
    return { box, render: renderBox };
  }

  function render(): void {
    const st = player.state;
    const t = i18n.t;
    setText(title, tx(lesson.data.title));
    setText(intro, tx(lesson.data.introduction));
    prog.value = st.progress;
    prog.setAttribute('aria-label', t('lesson.progress'));
    explore.hidden = st.mode !== 'explore';
    setText(explore, t('lesson.explore'));
    stepBox.hidden = st.mode === 'explore';
    const step = player.currentStep;
    if (step) {
      setText(stepNumber, t('lesson.step', { n: st.stepIndex + 1, total: st.steps.length }));
      setText(instructions, tx(step.instructions));
      instructions.hidden = false;
      const shown = (step.hints ?? []).slice(0, st.hints[step.id] ?? 0).map(tx);
      const items = Array.from(hints.children) as HTMLElement[];
      shown.forEach((h, i) => {
        const li = items[i] ?? hints.appendChild(el('li'));
        setText(li, h);
      });
      for (const li of items.slice(shown.length)) li.remove();
      const more = (step.hints?.length ?? 0) > shown.length;
      setText(hintButton, more ? t('lesson.hint') : t('lesson.noMoreHints'));
      hintButton.disabled = !more;
      hintButton.hidden = false;
    } else {
      setText(stepNumber, t('lesson.allStepsDone'));
      instructions.hidden = true;
      hints.replaceChildren();
      if (document.activeElement === hintButton) stepNumber.focus();
      hintButton.hidden = true;
    }
    setText(questionsTitle, t('lesson.questions'));
    for (const q of questions) q.render();
    setText(status, st.status === 'passed' ? t('lesson.passed') : st.status === 'failed' ? t('lesson.failed') : t('lesson.inProgress'));
    status.className = `lesson-status lesson-${st.status}`;
    setText(score, t('lesson.score', { raw: fmt(st.score.raw), max: fmt(st.score.max) }));
    setText(finish, t('lesson.finish'));
    if (st.finished && finish.isConnected) {
      const hadFocus = document.activeElement === finish;
      finish.remove();
      if (hadFocus) status.focus();
    } else if (!st.finished && !finish.isConnected) status.after(score, finish);
    if (reset) setText(reset, t('lesson.reset'));
    if (keysLang !== i18n.language) {
      keysLang = i18n.language;
      setText(keysSummary, t('keys.title'));
      keys.replaceChildren(keysSummary, keyList(t));
    }
  }
  let keysLang = '';
  stepNumber.tabIndex = -1;

  const offPlayer = player.subscribe(() => render());
  const offLang = i18n.onChange(() => render());
  render();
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
