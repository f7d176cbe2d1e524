// The liquid model's version: raised whenever a change to the physics makes the same inputs
// give different numbers (MODEL.md's model as implemented here). Action logs carry it, so a log
// recorded with an older model still replays, but its totals are compared with the browser's
// only when the versions match. 1: the first model; 2: rim overflow, the rim-integrated weir,
// damping from the boundary layers; 3: temperature, gas, redox, wall films, puddles and solids
// in the liquid; 4: the chemistry solves only on the model's own schedule (when built, in the
// step, cold after a restore), never for a report, so its solve times and warm starts — and
// through heat and melting the liquid — are not 3's.
export const MODEL_VERSION = 4;
