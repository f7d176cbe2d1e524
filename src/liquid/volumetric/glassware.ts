// Volumetric glassware: the 50 mL burette, the 10 and 25 mL volumetric pipettes,
// the 10 mL graduated pipette, the 10, 100 and 250 mL graduated cylinders and the 100 and
// 250 mL volumetric flasks, and the funnel that fills a burette, as inner radius profiles with their printed scale or calibration
// mark. Dimensions follow class-A catalogue items (docs/model.md "Volumetric glassware" names
// them); where a real tip is finer than the surface grid resolves (2 mm radius), the tip is
// drawn at 2 mm and the scale is computed from this profile, so the marks are where this glass
// holds the stated volume. SI units (m, m³). Builds ContainerShape objects itself (no import of
// shape.ts's values: shape.ts spreads these presets into PRESETS).

import * as pm from '../math/portable';
import type { ContainerShape, Spout, VolumeScale } from '../geometry/shape';
import { type ProfilePoint, RadiusProfile } from '../geometry/profile';

const ML = 1e-6;

function shape(kind: ContainerShape['kind'], points: ProfilePoint[], wall: number, spout: Spout | null, scale: ((p: RadiusProfile) => VolumeScale) | null, stopcock = false): ContainerShape {
  const profile = new RadiusProfile(points);
  return { kind, profile, wall, spout, ...(scale ? { scale: scale(profile) } : {}), ...(stopcock ? { stopcock: true } : {}) };
}

/** The height of the cavity below the burette's 50 mL mark (the taper into the stopcock and a straight run), m. */
export const BURETTE_BELOW_SCALE = 0.03;

/**
 * A 50 mL class-A burette (after the DURAN® / DWK 50 mL burette with a PTFE stopcock, 0.1 mL
 * graduation): bore 11.5 mm, so 50 mL span 481 mm of scale; the 0 mark 45 mm below the top.
 * The cavity starts at the stopcock's bore (a 20 mm taper from 2 mm radius).
 */
export function burette50(): ContainerShape {
  const r = 0.00575;
  const span = (50 * ML) / (Math.PI * r * r);
  const pts = [
    { h: 0, r: 0.002 },
    { h: 0.02, r },
    { h: BURETTE_BELOW_SCALE + span + 0.045, r },
  ];
  return shape('burette', pts, 0.00125, null, (p) => ({ direction: 'down', zero: p.volumeBelow(BURETTE_BELOW_SCALE) + 50 * ML, range: 50 * ML, first: 0, minor: 0.1 * ML, major: 1 * ML }), true);
}

/** A graduated cylinder, tall form with a spout (ISO 4788 class A, after DURAN® 21 390 series). */
function cylinder(radius: number, height: number, nominal: number, minor: number, major: number, first: number): ContainerShape {
  return shape('graduated-cylinder', [{ h: 0, r: radius }, { h: height, r: radius }], 0.0012, { azimuth: 0, depth: 0.003, halfWidth: 0.5 }, () => ({ direction: 'up', zero: 0, range: nominal, first, minor, major }));
}

/**
 * A volumetric pipette (ISO 648 class A, one mark, after the BRAND® volumetric pipette AS):
 * a lower stem to the tip, a cylindrical bulb, an upper stem with the ring mark. Calibrated to
 * deliver: the mark sits where the pipette holds its nominal volume plus the residue that stays
 * in the tip (src/lab/pipette.ts), so what it delivers is the nominal volume.
 */
function volumetricPipette(nominal: number, bulbRadius: number, residue: number): ContainerShape {
  const stem = 0.002;
  const lower = 0.11;
  const taper = 0.012;
  const markAbove = 0.07;
  const stemArea = Math.PI * stem * stem;
  // The bulb's length makes the volume up to the mark nominal + residue.
  const taperVol = (Math.PI * taper * (stem * stem + stem * bulbRadius + bulbRadius * bulbRadius)) / 3;
  const fixed = stemArea * lower + 2 * taperVol + stemArea * markAbove;
  const bulb = (nominal + residue - fixed) / (Math.PI * bulbRadius * bulbRadius);
  const hTop = lower + 2 * taper + bulb;
  const pts = [
    { h: 0, r: stem },
    { h: lower, r: stem },
    { h: lower + taper, r: bulbRadius },
    { h: lower + taper + bulb, r: bulbRadius },
    { h: hTop, r: stem },
    { h: hTop + markAbove + 0.12, r: stem },
  ];
  return shape('pipette', pts, 0.001, null, () => ({ direction: 'mark', zero: nominal + residue, range: nominal, first: nominal, minor: nominal, major: nominal }));
}

/** Tip residue of a volumetric pipette after free delivery and a 3 s touch-off, m³ (about 1 % of the nominal: a documented approximation). */
export const PIPETTE_RESIDUE: Readonly<Record<'pipette-10' | 'pipette-25', number>> = { 'pipette-10': 0.1 * ML, 'pipette-25': 0.2 * ML };

/** A 10 mL graduated pipette (ISO 835 class A, type 1 after BRAND® Mohr type: 0.1 mL steps, 0 at the top). */
function graduatedPipette10(): ContainerShape {
  const r = 0.0038;
  const below = 0.04;
  const span = (10 * ML) / (Math.PI * r * r);
  const pts = [
    { h: 0, r: 0.002 },
    { h: 0.03, r },
    { h: below + span + 0.06, r },
  ];
  return shape('pipette', pts, 0.001, null, (p) => ({ direction: 'down', zero: p.volumeBelow(below) + 10 * ML, range: 10 * ML, first: 0, minor: 0.1 * ML, major: 1 * ML }));
}

/**
 * A volumetric flask (ISO 1042 class A, after DURAN® 24 671 series): a round bulb on a flat
 * base, a narrow neck with the ring mark 40 mm up it. The bulb's radius is found so that the
 * flask holds the nominal volume at the mark.
 */
function volumetricFlask(nominal: number, neck: number, neckLength: number): ContainerShape {
  const markUp = 0.04;
  const build = (R: number) => {
    // A sphere of radius R cut by the bench at 0.35 R below its centre, up to where it narrows to the neck.
    const c = 0.65 * R;
    const pts: ProfilePoint[] = [];
    const aBase = -pm.atan2(0.65, Math.sqrt(1 - 0.65 * 0.65)); // the flat base's edge, from the equator
    const aTop = pm.acos(neck / R); // where the sphere narrows to the neck
    const n = 16;
    for (let i = 0; i <= n; i++) {
      const a = aBase + ((aTop - aBase) * i) / n;
      pts.push({ h: c + R * pm.sin(a), r: R * pm.cos(a) });
    }
    pts[0].h = 0;
    const hNeck = pts[pts.length - 1].h;
    pts.push({ h: hNeck + neckLength, r: neck });
    return { pts, hNeck };
  };
  let lo = 0.01;
  let hi = 0.1;
  for (let i = 0; i < 60; i++) {
    const R = 0.5 * (lo + hi);
    const { pts, hNeck } = build(R);
    const v = new RadiusProfile(pts).volumeBelow(hNeck + markUp);
    if (v > nominal) hi = R;
    else lo = R;
  }
  const { pts } = build(0.5 * (lo + hi));
  return shape('volumetric-flask', pts, 0.0015, null, () => ({ direction: 'mark', zero: nominal, range: nominal, first: nominal, minor: nominal, major: nominal }));
}

/** A funnel's stem: its bore (m), and how far it reaches into the glass it stands in (m). */
export const FUNNEL_STEM_BORE = 0.005;
export const FUNNEL_STEM_INSERT = 0.03;

/**
 * A short-stem glass funnel, 55 mm across the top, 60° cone, stem 50 mm long with a 5 mm bore and
 * 7.5 mm outside (the common size for filling a burette or a volumetric flask's neck; typical
 * catalogue dimensions, not one item). The cavity starts at the stem's end (h 0); the liquid
 * runs out there, always open (src/lab/funnel.ts).
 */
function funnel55(): ContainerShape {
  const stem = FUNNEL_STEM_BORE / 2;
  const top = 0.0275;
  const stemLength = 0.05;
  const cone = (top - stem) / pm.tan(Math.PI / 6);
  const pts = [
    { h: 0, r: stem },
    { h: stemLength, r: stem },
    { h: stemLength + cone, r: top },
    { h: stemLength + cone + 0.004, r: top },
  ];
  return shape('funnel', pts, 0.00125, null, null);
}

export const VOLUMETRIC_PRESETS = {
  'funnel-55': funnel55,
  'burette-50': burette50,
  'pipette-10': () => volumetricPipette(10 * ML, 0.0075, PIPETTE_RESIDUE['pipette-10']),
  'pipette-25': () => volumetricPipette(25 * ML, 0.0105, PIPETTE_RESIDUE['pipette-25']),
  'graduated-pipette-10': graduatedPipette10,
  'cylinder-10': () => cylinder(0.0065, 0.1, 10 * ML, 0.2 * ML, 1 * ML, 1 * ML),
  'cylinder-100': () => cylinder(0.0135, 0.21, 100 * ML, 1 * ML, 10 * ML, 10 * ML),
  'cylinder-250': () => cylinder(0.019, 0.26, 250 * ML, 2 * ML, 20 * ML, 20 * ML),
  'vol-flask-100': () => volumetricFlask(100 * ML, 0.0065, 0.11),
  'vol-flask-250': () => volumetricFlask(250 * ML, 0.0078, 0.13),
} as const satisfies Record<string, () => ContainerShape>;
