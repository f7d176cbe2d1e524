// A volume in mL as the screen reader says it: whole millilitres from 10 mL, one decimal from
// 1 mL, two below.

export function fmtVolume(v: number): string {
  return v >= 10 ? v.toFixed(0) : v >= 1 ? v.toFixed(1) : v.toFixed(2);
}
