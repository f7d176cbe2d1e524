// fast-check arbitraries for experiment files (for the property tests): any shape of glass the
// schema allows (down to the 2 mm capillary), any contents, start tilts, droppers, rods and
// every kind of action, with short runs. Values are in the file's units (mm, mL, s, degrees);
// many draws are invalid on purpose (over capacity, clashing actions) and the loader refuses
// them, so a property keeps only what parseExperimentValue accepts.
import fc from 'fast-check';
import { DEFAULT_KNOWN_SOLUTIONS } from '../../src/experiment';
import { PRESET_NAMES } from '../../src/liquid/geometry/shape';

const radius = fc.double({ min: 2, max: 80, noNaN: true });
const height = fc.double({ min: 5, max: 250, noNaN: true });

const shape = fc.oneof(
  fc.record({ kind: fc.constantFrom('cylinder', 'test-tube', 'graduated-cylinder'), inner_radius_mm: radius, height_mm: height }),
  fc.record({ kind: fc.constant('beaker'), inner_radius_mm: radius, height_mm: height, spout_depth_mm: fc.double({ min: 0, max: 4, noNaN: true }) }),
  fc.record({
    kind: fc.constant('erlenmeyer'),
    base_radius_mm: fc.double({ min: 20, max: 80, noNaN: true }),
    neck_radius_mm: fc.double({ min: 2, max: 20, noNaN: true }),
    cone_height_mm: height,
    neck_height_mm: fc.double({ min: 1, max: 50, noNaN: true }),
  }),
);

const glass = fc.oneof({ arbitrary: fc.record({ preset: fc.constantFrom(...PRESET_NAMES) }), weight: 1 }, { arbitrary: fc.record({ shape }), weight: 3 });

const container = (i: number) =>
  fc.tuple(glass, fc.double({ min: 0, max: 1, noNaN: true }), fc.option(fc.double({ min: 0, max: 180, noNaN: true }), { nil: undefined })).map(([g, fill, tilt]) => ({
    id: `C${i}`,
    ...g,
    position_mm: [i * 160, 0, 0],
    ...(tilt !== undefined ? { tilt_deg: tilt } : {}),
    // a fraction of a small glass's volume: large glasses get little, tiny ones may overflow (refused)
    contents: { volume_mL: fill * 30, color: '#3a7bd5' },
  }));

const dur = fc.double({ min: 0, max: 0.4, noNaN: true });

const action = (n: number) => {
  const c = fc.integer({ min: 0, max: n - 1 }).map((i) => `C${i}`);
  return fc.oneof(
    fc.record({ pour: fc.record({ from: c, into: c, tilt_deg: fc.double({ min: 0, max: 180, noNaN: true }), for_s: dur }) }),
    fc.record({ tilt: fc.record({ container: c, tilt_deg: fc.double({ min: 0, max: 180, noNaN: true }), over_s: dur }) }),
    fc.record({ shake: fc.record({ container: c, amplitude_mm: fc.double({ min: 0, max: 100, noNaN: true }), hz: fc.double({ min: 0, max: 30, noNaN: true }), for_s: dur }) }),
    fc.record({ stir: fc.record({ in: c, turns_per_s: fc.double({ min: 0, max: 10, noNaN: true }), direction: fc.constantFrom('cw', 'ccw'), radius_mm: fc.double({ min: 0, max: 20, noNaN: true }), for_s: dur }) }),
    fc.record({ drip: fc.record({ from: fc.constant('d0'), into: c, drops: fc.integer({ min: 1, max: 5 }), interval_s: fc.double({ min: 0.05, max: 0.2, noNaN: true }) }) }),
    fc.record({ move: fc.record({ object: c, to_mm: fc.tuple(fc.double({ min: -300, max: 300, noNaN: true }), fc.double({ min: 0, max: 300, noNaN: true }), fc.constant(0)), over_s: dur }) }),
    fc.record({ wait: fc.record({ for_s: dur }) }),
    fc.record({ faucet: fc.record({ on: fc.boolean(), flow_mL_s: fc.double({ min: 0, max: 200, noNaN: true }) }) }),
  );
};

/** An experiment file as JSON, with until_s in (0, maxUntil]. */
export const experimentFile = (maxUntil: number) =>
  fc.integer({ min: 1, max: 4 }).chain((n) =>
    fc.record({
      until_s: fc.double({ min: 0.05, max: maxUntil, noNaN: true }),
      containers: fc.tuple(...Array.from({ length: n }, (_, i) => container(i))),
      droppers: fc.constant([{ id: 'd0', solution: 'NaOH', conc_M: 0.1 }]),
      actions: fc.array(fc.tuple(fc.option(fc.double({ min: 0, max: 2, noNaN: true }), { nil: undefined }), action(n)).map(([at, a]) => (at === undefined ? a : { at_s: at, ...a })), { maxLength: 4 }),
    }),
  );

export const SOLUTIONS = DEFAULT_KNOWN_SOLUTIONS;
