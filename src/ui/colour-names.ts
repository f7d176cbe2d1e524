// Colour names for descriptions: an sRGB hex from the lab's report turned into a
// hue and a lightness word ("pale blue", "deep red", "colourless"), as locale keys, so
// colour-blind learners and screen-reader users hear the colour the glass shows.

export type HueName = 'red' | 'orange' | 'yellow' | 'yellowGreen' | 'green' | 'blueGreen' | 'blue' | 'violet' | 'purple' | 'pink' | 'brown';
export type NeutralName = 'colourless' | 'white' | 'grey' | 'black';
export interface ColourName {
  name: HueName | NeutralName;
  modifier: 'pale' | 'deep' | null;
}

/** The hue and lightness of an sRGB hex colour. `solid`: a precipitate (white, not colourless). */
export function colourName(hex: string, solid = false): ColourName | null {
  const m = /^#?([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(hex.trim());
  if (!m) return null;
  const [r, g, b] = [m[1], m[2], m[3]].map((x) => Number.parseInt(x, 16) / 255);
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const c = max - min;
  const l = (max + min) / 2;
  if (c < 0.07) {
    if (l >= 0.85) return { name: solid ? 'white' : 'colourless', modifier: null };
    return { name: l >= 0.3 ? 'grey' : 'black', modifier: null };
  }
  let h = max === r ? ((g - b) / c) % 6 : max === g ? (b - r) / c + 2 : (r - g) / c + 4;
  h = (h * 60 + 360) % 360;
  let name: HueName;
  if (h < 12 || h >= 345) name = l > 0.7 ? 'pink' : 'red';
  else if (h < 40) name = l < 0.4 ? 'brown' : 'orange';
  else if (h < 68) name = l < 0.3 ? 'brown' : 'yellow';
  else if (h < 85) name = 'yellowGreen';
  else if (h < 160) name = 'green';
  else if (h < 195) name = 'blueGreen';
  else if (h < 255) name = 'blue';
  else if (h < 272) name = 'violet';
  else if (h < 295) name = 'purple';
  else name = 'pink';
  const pale = l >= 0.8 || (l >= 0.62 && c < 0.5);
  const deep = !pale && l < 0.3 && name !== 'brown';
  return { name, modifier: pale ? 'pale' : deep ? 'deep' : null };
}

/** The colour's words in the current language (locale keys colour.<name>, colour.mod.<modifier>). */
export function colourWords(hex: string, t: (key: string, v?: Record<string, string | number>) => string, solid = false): string {
  const n = colourName(hex, solid);
  if (!n) return '';
  const name = t(`colour.${n.name}`);
  return n.modifier ? t('colour.modified', { mod: t(`colour.mod.${n.modifier}`), name }) : name;
}
