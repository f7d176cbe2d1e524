// Glassware shapes: an inner radius profile plus a lip (with an optional spout, a low point
// in the lip) and a wall thickness. Dimensions here are SI metres; experiment files give mm
// and are converted at the edge. MODEL.md §1 (the container that holds volume liquid).

import * as pm from '../math/portable';
import { RadiusProfile, type ProfilePoint } from './profile';
import { VOLUMETRIC_PRESETS } from '../volumetric/glassware';

export type ShapeKind = 'cylinder' | 'beaker' | 'erlenmeyer' | 'test-tube' | 'graduated-cylinder' | 'burette' | 'pipette' | 'volumetric-flask' | 'funnel';

export interface Spout {
  /** azimuth of the spout in the container's local frame, rad (0 is local +x, π/2 local +z) */
  azimuth: number;
  /** how far the lowest point of the spout sits below the rim, m */
  depth: number;
  /** half the angular width of the notch, rad */
  halfWidth: number;
}

export interface ContainerShape {
  kind: ShapeKind;
  profile: RadiusProfile;
  /** glass wall thickness, m */
  wall: number;
  spout: Spout | null;
  /** the volume scale or calibration mark printed on volumetric glassware; absent on plain glass */
  scale?: VolumeScale;
  /** a stopcock at the bottom of the cavity (a burette) */
  stopcock?: boolean;
}

/** A printed volume scale. Volumes in m³, heights in m above the inside bottom. */
export interface VolumeScale {
  /** 'up': reads the volume held (a cylinder, a graduated pipette read as held); 'down': reads from 0 at the top (a burette); 'mark': one calibration mark */
  direction: 'up' | 'down' | 'mark';
  /** 'down': the volume below the 0 mark; 'up': 0; 'mark': the volume at the mark, m³ */
  zero: number;
  /** the scale's range, m³: the last mark is `zero ∓ range` ('mark': the nominal volume) */
  range: number;
  /** the first mark drawn ('up' cylinders start above 0), m³ of reading */
  first: number;
  /** between minor marks, m³ of reading */
  minor: number;
  /** between long, numbered marks, m³ of reading */
  major: number;
}

/** Height of the lip above the inside bottom at local azimuth φ, m. */
export function lipHeight(shape: ContainerShape, phi: number): number {
  const H = shape.profile.height;
  const s = shape.spout;
  if (!s) return H;
  let d = Math.abs(phi - s.azimuth) % (2 * Math.PI);
  if (d > Math.PI) d = 2 * Math.PI - d;
  if (d >= s.halfWidth) return H;
  return H - s.depth * 0.5 * (1 + pm.cos((Math.PI * d) / s.halfWidth));
}

export interface CylinderDims {
  radius: number;
  height: number;
}

export function makeShape(kind: ShapeKind, points: ProfilePoint[], wall: number, spout: Spout | null): ContainerShape {
  // The outflow is the weir integrated along the rim's actual shape (pouring/rim-weir.ts), not
  // a fixed opening width.
  return { kind, profile: new RadiusProfile(points), wall, spout };
}

export function cylinder(d: CylinderDims, wall = 0.0015): ContainerShape {
  return makeShape('cylinder', [
    { h: 0, r: d.radius },
    { h: d.height, r: d.radius },
  ], wall, null);
}

export interface BeakerDims extends CylinderDims {
  spoutDepth?: number;
  spoutHalfWidth?: number;
}

const BEAKER_FILLET = 0.003;

export function beaker(d: BeakerDims, wall = 0.0018): ContainerShape {
  // A Griffin beaker: a cylinder with a small rounded heel at the bottom and a pouring spout.
  const f = Math.min(BEAKER_FILLET, d.radius * 0.2, d.height * 0.1);
  const pts: ProfilePoint[] = [{ h: 0, r: d.radius - f }];
  for (let i = 1; i <= 3; i++) {
    const a = (i / 3) * (Math.PI / 2);
    pts.push({ h: f - f * pm.cos(a), r: d.radius - f + f * pm.sin(a) });
  }
  pts.push({ h: d.height, r: d.radius });
  return makeShape('beaker', pts, wall, {
    azimuth: 0,
    depth: d.spoutDepth ?? 0.004,
    halfWidth: d.spoutHalfWidth ?? 0.35,
  });
}

export interface ErlenmeyerDims {
  baseRadius: number;
  neckRadius: number;
  coneHeight: number;
  neckHeight: number;
}

export function erlenmeyer(d: ErlenmeyerDims, wall = 0.0018): ContainerShape {
  const f = Math.min(0.004, d.baseRadius * 0.15);
  return makeShape('erlenmeyer', [
    { h: 0, r: d.baseRadius - f },
    { h: f * 0.3, r: d.baseRadius - f * 0.3 },
    { h: f, r: d.baseRadius },
    { h: d.coneHeight, r: d.neckRadius },
    { h: d.coneHeight + d.neckHeight, r: d.neckRadius },
  ], wall, null);
}

export function testTube(d: CylinderDims, wall = 0.001): ContainerShape {
  // Round bottom: a hemisphere of the tube's radius, in 8 rings, then the straight tube.
  const R = d.radius;
  const pts: ProfilePoint[] = [{ h: 0, r: 0 }];
  const rings = 8;
  for (let i = 1; i <= rings; i++) {
    const a = (i / rings) * (Math.PI / 2);
    pts.push({ h: R - R * pm.cos(a), r: R * pm.sin(a) });
  }
  pts.push({ h: Math.max(d.height, R * 1.5), r: R });
  return makeShape('test-tube', pts, wall, null);
}

export function graduatedCylinder(d: CylinderDims, wall = 0.0015): ContainerShape {
  return makeShape('graduated-cylinder', [
    { h: 0, r: d.radius },
    { h: d.height, r: d.radius },
  ], wall, { azimuth: 0, depth: 0.003, halfWidth: 0.5 });
}

/** Named glassware with real-world dimensions (inner), in metres; the volumetric glassware is in volumetric/glassware.ts. */
export const PRESETS = {
  ...VOLUMETRIC_PRESETS,
  'beaker-250': () => beaker({ radius: 0.0335, height: 0.095 }),
  'beaker-100': () => beaker({ radius: 0.024, height: 0.07 }),
  'beaker-600': () => beaker({ radius: 0.0425, height: 0.125 }),
  'erlenmeyer-250': () => erlenmeyer({ baseRadius: 0.04, neckRadius: 0.015, coneHeight: 0.105, neckHeight: 0.035 }),
  'test-tube': () => testTube({ radius: 0.007, height: 0.15 }),
  'graduated-cylinder-100': () => graduatedCylinder({ radius: 0.0135, height: 0.22 }),
  'cylinder-70': () => cylinder({ radius: 0.035, height: 0.095 }),
} as const satisfies Record<string, () => ContainerShape>;

export type PresetName = keyof typeof PRESETS;

export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

export function preset(name: PresetName): ContainerShape {
  return PRESETS[name]();
}
