// Closed-form checks of glassware geometry: upright level, tilted volume, spill onset.
import { describe, expect, it } from 'vitest';
import { RadiusProfile } from '../src/liquid/geometry/profile';
import { cylinder, erlenmeyer, PRESET_NAMES, preset } from '../src/liquid/geometry/shape';
import { capacityAt, planeForVolume, volumeUnderPlane, type LipPoint } from '../src/liquid/geometry/tilted';

describe('upright volume and level', () => {
  it('a cylinder holds πR²h below level h, and the inverse is exact', () => {
    const c = cylinder({ radius: 0.03, height: 0.1 });
    for (const h of [0.001, 0.02, 0.05, 0.099]) {
      const v = Math.PI * 0.03 ** 2 * h;
      expect(c.profile.volumeBelow(h)).toBeCloseTo(v, 15);
      expect(c.profile.levelFor(v)).toBeCloseTo(h, 12);
    }
  });

  it('a cone (apex down) fills to h = (3V/(π tan²α))^{1/3}', () => {
    const R = 0.04;
    const H = 0.08;
    const cone = new RadiusProfile([
      { h: 0, r: 0 },
      { h: H, r: R },
    ]);
    const tanA = R / H;
    for (const v of [1e-6, 1e-5, 5e-5]) {
      const h = Math.cbrt((3 * v) / (Math.PI * tanA * tanA));
      expect(cone.levelFor(v)).toBeCloseTo(h, 10);
    }
  });

  it('an Erlenmeyer flask (a cone widening downward) round-trips volume and level', () => {
    const f = erlenmeyer({ baseRadius: 0.04, neckRadius: 0.015, coneHeight: 0.1, neckHeight: 0.03 });
    for (const v of [2e-6, 5e-5, 1.5e-4, f.profile.totalVolume * 0.99]) {
      expect(f.profile.volumeBelow(f.profile.levelFor(v))).toBeCloseTo(v, 12);
    }
  });
});

describe('tilted volume', () => {
  it('the volume under a tilted plane in a cylinder matches πR²·(mean height) when the plane spans the cross-section', () => {
    const R = 0.03;
    const H = 0.1;
    const c = cylinder({ radius: R, height: H });
    for (const th of [0.1, 0.4, 0.7]) {
      const ny = Math.cos(th);
      const nx = Math.sin(th);
      // plane n·p = s meets the axis at height s/ny; it spans the disc when R·tanθ < s/ny < H − R·tanθ.
      const hAxis = 0.05;
      const s = hAxis * ny;
      expect(volumeUnderPlane(c.profile, nx, ny, 0, s)).toBeCloseTo(Math.PI * R * R * hAxis, 12);
    }
  });

  it('the volume under a plane that cuts the bottom of a cylinder is the cylindrical wedge', () => {
    // Wedge: plane through the bottom at a chord; V = (2/3)R³·tanθ for a plane through a diameter.
    const R = 0.03;
    const c = cylinder({ radius: R, height: 0.1 });
    const th = 1.0;
    const nx = Math.sin(th);
    const ny = Math.cos(th);
    // plane through the bottom diameter (x=0, y=0): s = 0; the liquid side is n·p < 0, x < 0.
    expect(volumeUnderPlane(c.profile, nx, ny, 0, 0)).toBeCloseTo((2 / 3) * R ** 3 * Math.tan(th), 10);
  });

  it('the plane found for a volume holds exactly that volume', () => {
    for (const name of PRESET_NAMES) {
      const shape = preset(name);
      const v = shape.profile.totalVolume * 0.4;
      for (const th of [0, 0.3, 1.2, 2.5]) {
        const s = planeForVolume(shape.profile, Math.sin(th), Math.cos(th), 0, v);
        expect(volumeUnderPlane(shape.profile, Math.sin(th), Math.cos(th), 0, s) / v).toBeCloseTo(1, 9);
      }
    }
  });

  it('a cylinder filled to h ≥ H/2 spills exactly when tan θ > (H − h)/R', () => {
    const R = 0.035;
    const H = 0.095;
    const c = cylinder({ radius: R, height: H });
    const lip: LipPoint = { s: 0, phi: 0 };
    for (const h of [0.05, 0.07, 0.09]) {
      const v = Math.PI * R * R * h;
      const th = Math.atan((H - h) / R);
      const cap = (t: number) => capacityAt(c, Math.sin(t), Math.cos(t), 0, lip);
      expect(cap(th) / v).toBeCloseTo(1, 9);
      expect(cap(th - 1e-4)).toBeGreaterThan(v);
      expect(cap(th + 1e-4)).toBeLessThan(v);
    }
  });
});
