// Outflow over the lowest point of the lip: the rectangular sharp-crested weir law
//   Q = C_d · (2/3) · √(2g) · b · h^{3/2}
// with h the head (height of the free surface above the lip point, m), b the effective
// width of the opening (m: the spout notch, or a chord of the plain rim), C_d = 0.62
// (the textbook discharge coefficient of a sharp-crested weir). MODEL.md §1 (pouring).

export const WEIR_DISCHARGE_COEFF = 0.62;
export const GRAVITY = 9.81;

/** Volume flow over the weir, m³/s. */
export function weirFlow(head: number, width: number, g = GRAVITY): number {
  if (!(head > 0) || !(width > 0)) return 0;
  return WEIR_DISCHARGE_COEFF * (2 / 3) * Math.sqrt(2 * g) * width * head * Math.sqrt(head);
}

/** Mean exit speed of the liquid leaving the weir, m/s: Q / (b · (2/3)h), i.e. C_d·√(2gh). */
export function weirExitSpeed(head: number, g = GRAVITY): number {
  if (!(head > 0)) return 0;
  return WEIR_DISCHARGE_COEFF * Math.sqrt(2 * g * head);
}
