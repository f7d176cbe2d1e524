// Reading a volumetric scale. The scale is calibrated for the bottom of the
// meniscus: a mark for reading R sits where the meniscus bottom is when the glass holds the
// volume R stands for, i.e. at the flat level holding that volume minus the meniscus's mean
// height (meniscus.ts). So the true reading is a function of the volume alone — `reading_mL`
// in the report — and the marks drawn by the view are where the meniscus bottom must sit.
// Units: SI (m, m³); readings in m³ (the report converts to mL). docs/model.md "Reading the meniscus".

import type { ContainerShape, VolumeScale } from '../geometry/shape';
import { meniscus } from './meniscus';

/** The volume the glass holds when its scale reads `reading` (m³ of reading → m³ held). */
export function volumeForReading(s: VolumeScale, reading: number): number {
  return s.direction === 'down' ? s.zero - reading : s.direction === 'mark' ? s.zero : reading;
}

/** The scale's true reading for `volume` m³ held (m³), or null for a glass without a graduated scale (a volumetric flask or pipette: one mark). */
export function trueReading(shape: ContainerShape, volume: number): number | null {
  const s = shape.scale;
  if (!s || s.direction === 'mark') return null;
  return s.direction === 'down' ? s.zero - volume : volume;
}

/** The height above the inside bottom of the meniscus's lowest point for `volume` m³ held upright, m. */
export function meniscusBottom(shape: ContainerShape, volume: number): number {
  const p = shape.profile;
  const h = p.levelFor(volume);
  return Math.max(0, h - meniscus(p.radiusAt(h)).meanHeight);
}

/** The height of the mark for `reading` (m³ of reading), m above the inside bottom. */
export function markHeight(shape: ContainerShape, reading: number): number {
  return meniscusBottom(shape, volumeForReading(shape.scale!, reading));
}

export interface ScaleMark {
  /** m above the inside bottom */
  h: number;
  /** the reading it stands for, m³ */
  value: number;
  /** a long mark */
  major: boolean;
  /** numbered */
  label: boolean;
}

/** Every mark of a glass's scale, from the first to the last (a volumetric glass: its one ring mark). */
export function scaleMarks(shape: ContainerShape): ScaleMark[] {
  const s = shape.scale;
  if (!s) return [];
  if (s.direction === 'mark') return [{ h: markHeight(shape, s.range), value: s.range, major: true, label: false }];
  const n = Math.round((s.range - s.first) / s.minor);
  const perMajor = Math.max(1, Math.round(s.major / s.minor));
  const marks: ScaleMark[] = [];
  for (let i = 0; i <= n; i++) {
    const value = s.first + i * s.minor;
    const k = Math.round(value / s.minor);
    const major = k % perMajor === 0;
    marks.push({ h: markHeight(shape, value), value, major, label: major });
  }
  return marks;
}
