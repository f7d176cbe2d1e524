// The titration curve plot (issue 6): pH 0–14 against the volume added, drawn on a canvas 2D
// context. `plotGeometry` is the pure part (axes and the polyline in pixels), tested headless.

import type { CurvePoint } from '../lesson/Notebook';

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

export function drawCurve(ctx: CanvasRenderingContext2D, curve: readonly CurvePoint[], width: number, height: number, labels: { x: string; y: string }): void {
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
}

function niceCeil(x: number): number {
  const e = 10 ** Math.floor(Math.log10(x));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * e >= x) return m * e;
  return 10 * e;
}

function clamp(x: number, a: number, b: number): number {
  return Math.min(b, Math.max(a, x));
}
