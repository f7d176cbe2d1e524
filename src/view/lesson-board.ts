// The lesson player in VR: a board standing behind the bench, drawn into a
// CanvasTexture — the lesson title, the current step, the hints shown, progress, a choice
// question's answers as rows and a row of buttons — that a controller ray can point at. hit() maps a ray to a button id through the
// plane's uv. The app decides what the buttons do; this file only draws and hit-tests.

import { wrapLines } from './text-wrap';
import { CanvasBoard } from './canvas-board';

export interface BoardContent {
  title: string;
  step: string;
  instructions: string;
  hints: readonly string[];
  /** 0..1 */
  progress: number;
  status: string;
  /** full-width rows above the buttons (a choice question's answers), pointed at like buttons */
  choices?: readonly { id: string; label: string }[];
  buttons: readonly { id: string; label: string; enabled: boolean }[];
}

const W = 1024;
const H = 640;
const FONT = "sans-serif, 'Noto Sans CJK JP'";
const BUTTON_Y = H - 110;
const BUTTON_H = 80;
const ROW_H = 54;

export class LessonBoard extends CanvasBoard {
  /** the last content drawn (the test hook reads it) */
  content: BoardContent | null = null;

  constructor(width_m = 0.7) {
    super('lesson-board', width_m, W, H);
  }

  draw(c: BoardContent): void {
    this.content = c;
    const ctx = this.canvas.getContext('2d')!;
    ctx.fillStyle = '#fbfaf5';
    ctx.fillRect(0, 0, W, H);
    ctx.strokeStyle = '#2d4a5a';
    ctx.lineWidth = 8;
    ctx.strokeRect(4, 4, W - 8, H - 8);
    ctx.fillStyle = '#14232c';
    ctx.textBaseline = 'top';
    ctx.font = `bold 40px ${FONT}`;
    let y = wrap(ctx, c.title, 36, 30, W - 72, 46, 2);
    ctx.fillStyle = '#2d4a5a';
    ctx.fillRect(36, y + 8, W - 72, 14);
    ctx.fillStyle = '#3aa05a';
    ctx.fillRect(36, y + 8, (W - 72) * Math.max(0, Math.min(1, c.progress)), 14);
    y += 40;
    ctx.fillStyle = '#14232c';
    ctx.font = `bold 34px ${FONT}`;
    ctx.fillText(c.step, 36, y);
    ctx.font = `30px ${FONT}`;
    ctx.fillText(c.status, W - 36 - ctx.measureText(c.status).width, y);
    y += 48;
    ctx.font = `32px ${FONT}`;
    y = wrap(ctx, c.instructions, 36, y, W - 72, 40, 4);
    ctx.fillStyle = '#6a4a00';
    ctx.font = `28px ${FONT}`;
    for (const h of c.hints) y = wrap(ctx, `• ${h}`, 48, y + 6, W - 96, 34, 3);
    this.boxes = [];
    const rows = c.choices ?? [];
    rows.forEach((r, i) => {
      const y0 = BUTTON_Y - 16 - (rows.length - i) * (ROW_H + 8);
      ctx.fillStyle = '#e4eef4';
      ctx.fillRect(36, y0, W - 72, ROW_H);
      ctx.strokeStyle = '#2d6a8a';
      ctx.lineWidth = 3;
      ctx.strokeRect(36, y0, W - 72, ROW_H);
      ctx.fillStyle = '#14232c';
      ctx.font = `28px ${FONT}`;
      ctx.fillText(r.label, 52, y0 + 12, W - 104);
      this.boxes.push({ id: r.id, x0: 36, x1: W - 36, y0, y1: y0 + ROW_H, enabled: true });
    });
    const n = c.buttons.length;
    const bw = n ? Math.min(300, (W - 72 - 24 * (n - 1)) / n) : 0;
    c.buttons.forEach((b, i) => {
      const x0 = 36 + i * (bw + 24);
      ctx.fillStyle = b.enabled ? '#2d6a8a' : '#9aa7ae';
      ctx.fillRect(x0, BUTTON_Y, bw, BUTTON_H);
      ctx.fillStyle = '#ffffff';
      ctx.font = `bold 32px ${FONT}`;
      const tw = ctx.measureText(b.label).width;
      ctx.fillText(b.label, x0 + Math.max(8, (bw - tw) / 2), BUTTON_Y + 22, bw - 16);
      this.boxes.push({ id: b.id, x0, x1: x0 + bw, y0: BUTTON_Y, y1: BUTTON_Y + BUTTON_H, enabled: b.enabled });
    });
    this.texture.needsUpdate = true;
  }
}

/** Draws text wrapped to maxW (words for English, characters for Japanese), at most maxLines lines (the last cut with …); returns the next y. */
function wrap(ctx: CanvasRenderingContext2D, text: string, x: number, y: number, maxW: number, lineH: number, maxLines: number): number {
  const lines = wrapLines(ctx, text, maxW);
  lines.slice(0, maxLines).forEach((l, i) => {
    ctx.fillText(i === maxLines - 1 && lines.length > maxLines ? `${l}…` : l, x, y);
    y += lineH;
  });
  return lines.length ? y : y + lineH;
}
