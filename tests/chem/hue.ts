// Test helper: HSV hue (degrees) and saturation of a '#rrggbb' colour, as a person would judge it.
export function hsv(hex: string): { hue: number; sat: number; val: number } {
  const n = Number.parseInt(hex.slice(1), 16);
  const r = ((n >> 16) & 255) / 255;
  const g = ((n >> 8) & 255) / 255;
  const b = (n & 255) / 255;
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const d = max - min;
  let hue = 0;
  if (d > 0) {
    if (max === r) hue = 60 * (((g - b) / d + 6) % 6);
    else if (max === g) hue = 60 * ((b - r) / d + 2);
    else hue = 60 * ((r - g) / d + 4);
  }
  return { hue, sat: max > 0 ? d / max : 0, val: max };
}

/** Pink/magenta as the eye names it: hue 290–360° or 0–15°, clearly saturated. */
export const isPink = (hex: string): boolean => {
  const { hue, sat } = hsv(hex);
  return sat > 0.12 && (hue >= 290 || hue <= 15);
};

/** Colourless: hardly any saturation. */
export const isColourless = (hex: string): boolean => hsv(hex).sat < 0.04;
