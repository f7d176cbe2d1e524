// The titration curve plot: pH 0–14 against the volume added, drawn on a canvas 2D
// context. `plotGeometry` is the pure part (axes and the polyline in pixels), tested headless.
// `equivalencePoint` finds the steepest part of the curve, which the plot marks
// and the notebook's text alternative and data table name.

import type { CurvePoint } from '../lesson/notebook';

export interface PlotGeometry {
  /** the polyline, [x, y] pixels */
  points: [number, number][];
  /** the largest volume on the x axis, mL */
  maxVolume_mL: number;
  plot: { left: number; top: number; width: number; height: number };
}

const PAD = { left: 34, right: 8, top: 8, bottom: 26 };

export function plotGeometry(curve: readonly CurvePoint[], width: number, height: number): PlotGeometry {
  const plot = { left: PAD.left, top: PAD.top, width: Math.max(1, width - PAD.left - PAD.right), height: Math.max(1, height - PAD.top - PAD.bottom) };
  const vmax = niceCeil(Math.max(1, ...curve.map((p) => p.added_mL)));
  const points = curve.map((p): [number, number] => [plot.left + (p.added_mL / vmax) * plot.width, plot.top + (1 - clamp(p.pH, 0, 14) / 14) * plot.height]);
  return { points, maxVolume_mL: vmax, plot };
}

/** The equivalence point: the middle of the steepest rise or fall (at least 1 pH unit per mL over a 1-unit step), or null. */
export function equivalencePoint(curve: readonly CurvePoint[]): CurvePoint | null {
  let best: CurvePoint | null = null;
  let steepest = 0;
  for (let i = 1; i < curve.length; i++) {
    const a = curve[i - 1];
    const b = curve[i];
    const dv = b.added_mL - a.added_mL;
    const dpH = Math.abs(b.pH - a.pH);
    if (dv <= 0 || dpH < 1) continue;
    const slope = dpH / dv;
    if (slope > steepest) {
      steepest = slope;
      best = { added_mL: (a.added_mL + b.added_mL) / 2, pH: (a.pH + b.pH) / 2 };
    }
  }
  return steepest >= 1 ? best : null;
}

export function drawCurve(ctx: CanvasRenderingContext2D, curve: readonly CurvePoint[], width: number, height: number, labels: { x: string; y: string; equivalence?: string }): void {
  const g = plotGeometry(curve, width, height);
  const { left, top, width: w, height: h } = g.plot;
  ctx.clearRect(0, 0, width, height);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  ctx.strokeStyle = '#dde3ea';
  ctx.lineWidth = 1;
  ctx.font = '10px sans-serif';
  ctx.fillStyle = '#445';
  for (let pH = 0; pH <= 14; pH += 2) {
    const y = top + (1 - pH / 14) * h;
    ctx.beginPath();
    ctx.moveTo(left, y);
    ctx.lineTo(left + w, y);
    ctx.stroke();
    ctx.fillText(String(pH), 4, y + 3);
  }
  for (let i = 0; i <= 4; i++) {
    const x = left + (i / 4) * w;
    ctx.fillText(String(Math.round((g.maxVolume_mL * i) / 4 * 10) / 10), x - 6, top + h + 12);
  }
  ctx.fillText(labels.x, left + w / 2 - 30, height - 2);
  ctx.fillText(labels.y, 4, top + 8);
  if (g.points.length === 0) return;
  ctx.strokeStyle = '#c2185b';
  ctx.lineWidth = 2;
  ctx.beginPath();
  g.points.forEach(([x, y], i) => {
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
  ctx.stroke();
  const eq = equivalencePoint(curve);
  if (!eq) return;
  const ex = left + (eq.added_mL / g.maxVolume_mL) * w;
  const ey = top + (1 - clamp(eq.pH, 0, 14) / 14) * h;
  ctx.strokeStyle = '#1d3f8a';
  ctx.lineWidth = 1;
  ctx.setLineDash([4, 3]);
  ctx.beginPath();
  ctx.moveTo(ex, top);
  ctx.lineTo(ex, top + h);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = '#1d3f8a';
  ctx.beginPath();
  ctx.arc(ex, ey, 4, 0, 2 * Math.PI);
  ctx.fill();
  if (labels.equivalence) ctx.fillText(labels.equivalence, Math.min(ex + 6, left + w - 90), top + 12);
}

function niceCeil(x: number): number {
  const e = 10 ** Math.floor(Math.log10(x));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * e >= x) return m * e;
  return 10 * e;
}

function clamp(x: number, a: number, b: number): number {
  return Math.min(b, Math.max(a, x));
}
