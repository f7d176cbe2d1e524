// URL parameters, validated against fixed vocabularies. Nothing from the URL reaches the DOM
// as markup; unknown values are ignored.

export interface LaunchParams {
  /** install the IWER emulated headset (Quest 3) before the VR button is made */
  xrEmulate: boolean;
  /** show the frame-time overlay from the start */
  perf: boolean;
}

export function parseParams(search: string): LaunchParams {
  const q = new URLSearchParams(search);
  return { xrEmulate: q.get('xr') === 'emulate', perf: q.has('perf') };
}
