// URL parameters, validated against fixed vocabularies. Nothing from the URL reaches the DOM
// as markup; unknown values are ignored.

export interface LaunchParams {
  /** install the IWER emulated headset (Quest 3) before the VR button is made */
  xrEmulate: boolean;
  /** show the frame-time overlay from the start */
  perf: boolean;
  /** particle renderer, for measurement: 'points' (default) or 'instanced' */
  particles: 'points' | 'instanced';
  /** keep the faucet running at this many particles per second into the sink (bench), 0 = off */
  stress: number;
}

export function parseParams(search: string): LaunchParams {
  const q = new URLSearchParams(search);
  const stress = Number.parseInt(q.get('stress') ?? '0', 10);
  return {
    xrEmulate: q.get('xr') === 'emulate',
    perf: q.has('perf'),
    particles: q.get('particles') === 'instanced' ? 'instanced' : 'points',
    stress: Number.isFinite(stress) ? Math.max(0, Math.min(40000, stress)) : 0,
  };
}
