// A small panel in the VR scene drawn into a CanvasTexture (the preferences in VR):
// a title and rows, each a label, its value and a few buttons, that a controller ray points at.
// hit() maps a ray to an enabled button's id through the plane's uv, as the lesson board does
// (src/view/lesson-board.ts). The app decides what the buttons do; this only draws and hit-tests.

import { CanvasBoard } from './canvas-board';

export interface BoardButton {
  id: string;
  label: string;
  enabled: boolean;
  /** drawn as pressed (a toggle that is on) */
  on?: boolean;
}

export interface BoardRow {
  label: string;
  /** a value shown between the label and the buttons (e.g. "90 cm") */
  value?: string;
  /** a note under the label (e.g. "set by this lesson") */
  note?: string;
  buttons: readonly BoardButton[];
}

export interface ButtonBoardContent {
  title: string;
  rows: readonly BoardRow[];
}

const FONT = "sans-serif, 'Noto Sans CJK JP'";
const PAD = 24;
const TITLE_H = 64;
const ROW_H = 72;
const GAP = 12;

export class ButtonBoard extends CanvasBoard {
  /** the last content drawn (the test hook reads it) */
  content: ButtonBoardContent | null = null;

  constructor(
    name: string,
    width_m: number,
    W: number,
    H: number,
    /** each button's width, px */
    private readonly buttonW = 130,
  ) {
    super(name, width_m, W, H, false);
  }

  draw(c: ButtonBoardContent): void {
    this.content = c;
    const { W, H } = this;
    const ctx = this.canvas.getContext('2d')!;
    ctx.fillStyle = '#10181d';
    ctx.fillRect(0, 0, W, H);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 6;
    ctx.strokeRect(3, 3, W - 6, H - 6);
    ctx.textBaseline = 'middle';
    this.boxes = [];
    let y = PAD;
    if (c.title) {
      ctx.fillStyle = '#ffffff';
      ctx.font = `bold 40px ${FONT}`;
      ctx.fillText(c.title, PAD, y + TITLE_H / 2 - 6, W - 2 * PAD);
      y += TITLE_H;
    }
    for (const r of c.rows) {
      const n = r.buttons.length;
      let x = W - PAD - n * this.buttonW - (n - 1) * GAP;
      const right = x;
      ctx.fillStyle = '#ffffff';
      ctx.font = `30px ${FONT}`;
      if (r.label) ctx.fillText(r.label, PAD, y + (r.note ? ROW_H / 2 - 12 : ROW_H / 2), Math.max(40, right - 2 * PAD - (r.value ? 110 : 0)));
      if (r.note) {
        ctx.fillStyle = '#ffd34d';
        ctx.font = `22px ${FONT}`;
        ctx.fillText(r.note, PAD, y + ROW_H / 2 + 18, right - 2 * PAD);
      }
      if (r.value) {
        ctx.fillStyle = '#ffffff';
        ctx.font = `bold 30px ${FONT}`;
        const tw = ctx.measureText(r.value).width;
        ctx.fillText(r.value, right - GAP - tw, y + ROW_H / 2);
      }
      for (const b of r.buttons) {
        const y0 = y + 8;
        const y1 = y + ROW_H - 8;
        ctx.fillStyle = !b.enabled ? '#55606a' : b.on ? '#ffd34d' : '#2d6a8a';
        ctx.fillRect(x, y0, this.buttonW, y1 - y0);
        ctx.strokeStyle = '#ffffff';
        ctx.lineWidth = 3;
        ctx.strokeRect(x, y0, this.buttonW, y1 - y0);
        ctx.fillStyle = b.on && b.enabled ? '#10181d' : '#ffffff';
        ctx.font = `bold 28px ${FONT}`;
        const tw = Math.min(this.buttonW - 12, ctx.measureText(b.label).width);
        ctx.fillText(b.label, x + (this.buttonW - tw) / 2, (y0 + y1) / 2, this.buttonW - 12);
        this.boxes.push({ id: b.id, x0: x, x1: x + this.buttonW, y0, y1, enabled: b.enabled });
        x += this.buttonW + GAP;
      }
      y += ROW_H;
    }
    this.texture.needsUpdate = true;
  }
}
