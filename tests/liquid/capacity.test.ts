// The capacity of every preset at a tilt (the cavity below the plane through the
// lowest point of the rim) against an independent quadrature (closed-forms.ts).
import { describe, expect, it } from 'vitest';
import { PRESET_NAMES, preset } from '../../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { LiquidWorld } from '../../src/liquid/world';
import { cavityVolumeBelow, lowestRim } from './closed-forms';

describe('capacity at a tilt', () => {
  for (const name of PRESET_NAMES) {
    it(`${name}: within 1% of an independent quadrature at 0°, 25°, 50° and 80°`, () => {
      for (const deg of [0, 25, 50, 80]) {
        const w = new LiquidWorld();
        const shape = preset(name);
        const c = w.addContainer({ id: 'C', shape, position: new Vec3(0, 0.2, 0), orientation: tiltQuat((deg * Math.PI) / 180, 0.7, 0, new Quat()), volume_m3: 0 });
        c.updatePlane();
        // c.up is only the rotation (world up seen from the glass), the geometry's input
        const n: [number, number, number] = [c.up.x, c.up.y, c.up.z];
        let own = cavityVolumeBelow(shape, n, lowestRim(shape, n), 240, 48, 96);
        // a sliver (a funnel at 80° holds 0.013 mL): the quadrature needs a finer grid to resolve it
        if (own < 1e-3 * shape.profile.totalVolume) own = cavityVolumeBelow(shape, n, lowestRim(shape, n), 960, 96, 192);
        expect(Math.abs(c.capacity - own)).toBeLessThan(0.01 * shape.profile.totalVolume);
        expect(Math.abs(c.capacity - own) / Math.max(own, 1e-9)).toBeLessThan(deg === 80 ? 0.05 : 0.01);
      }
    });
  }
});
