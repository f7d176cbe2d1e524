// The lesson as a card drawn on a canvas 2D context (issue 6 "a panel in the scene"): the app
// can use the canvas as a three.js CanvasTexture on a plane in VR and redraw it when the
// player or the language changes. Text is drawn, never parsed, so lesson text cannot inject.

import type { I18n } from '../i18n/index';
import type { LessonPlayer } from '../lesson/LessonPlayer';

export function drawLessonCard(ctx: CanvasRenderingContext2D, player: LessonPlayer, i18n: I18n, width: number, height: number): void {
  const st = player.state;
  const lang = i18n.language;
  const pad = Math.round(width * 0.05);
  ctx.fillStyle = 'rgba(250, 252, 255, 0.96)';
  ctx.fillRect(0, 0, width, height);
  let y = pad;
  const line = (text: string, px: number, colour: string, weight = 'normal') => {
    ctx.font = `${weight} ${px}px "Noto Sans CJK JP", "Noto Sans JP", sans-serif`;
    ctx.fillStyle = colour;
    for (const l of wrap(ctx, text, width - 2 * pad)) {
      y += px * 1.25;
      if (y > height - pad) return;
      ctx.fillText(l, pad, y);
    }
    y += px * 0.4;
  };
  const big = Math.round(width / 22);
  const small = Math.round(width / 32);
  line(player.lesson.data.title[lang], big, '#123', 'bold');
  const step = player.currentStep;
  if (st.mode === 'explore') line(i18n.t('lesson.explore'), small, '#234');
  else if (step) {
    line(i18n.t('lesson.step', { n: st.stepIndex + 1, total: st.steps.length }), small, '#456', 'bold');
    line(step.instructions[lang], small, '#123');
    for (const h of (step.hints ?? []).slice(0, st.hints[step.id] ?? 0)) line(`💡 ${h[lang]}`, small, '#7a5a00');
  } else line(i18n.t('lesson.allStepsDone'), small, '#456', 'bold');
  // progress bar
  const barY = height - pad - small;
  ctx.fillStyle = '#dde3ea';
  ctx.fillRect(pad, barY, width - 2 * pad, small * 0.6);
  ctx.fillStyle = st.status === 'failed' ? '#c62828' : '#2e7d32';
  ctx.fillRect(pad, barY, (width - 2 * pad) * st.progress, small * 0.6);
}

/** Greedy line breaking; CJK text breaks between any characters. */
export function wrap(ctx: Pick<CanvasRenderingContext2D, 'measureText'>, text: string, maxWidth: number): string[] {
  const tokens = text.match(/[\u3000-\u9fff\uff00-\uffef]|[^\s\u3000-\u9fff\uff00-\uffef]+\s*|\s+/g) ?? [];
  const lines: string[] = [];
  let cur = '';
  for (const t of tokens) {
    if (cur && ctx.measureText(cur + t).width > maxWidth) {
      lines.push(cur.trimEnd());
      cur = t.trimStart();
    } else cur += t;
  }
  if (cur.trim()) lines.push(cur.trimEnd());
  return lines;
}
