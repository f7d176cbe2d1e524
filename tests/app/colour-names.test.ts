// Colour names from the report's sRGB hex: hue and lightness words in both
// languages, for the colours the bench really shows.

import { describe, expect, it } from 'vitest';
import { createI18n } from '../../src/i18n/index';
import { colourName, colourWords } from '../../src/ui/colour-names';

describe('colour names', () => {
  it('names the bench colours by hue and lightness', () => {
    expect(colourName('#0046d4')).toEqual({ name: 'blue', modifier: null }); // 0.5 M copper sulfate
    expect(colourName('#b0008f')).toEqual({ name: 'pink', modifier: null }); // basic phenolphthalein
    expect(colourName('#fcff4c')?.name).toBe('yellow'); // iron(III) chloride
    expect(colourName('#ffffff')).toEqual({ name: 'colourless', modifier: null });
    expect(colourName('#f4f4f1', true)).toEqual({ name: 'white', modifier: null }); // AgCl
    expect(colourName('#9b4a1e')?.name).toBe('brown'); // Fe(OH)3
    expect(colourName('#f7d21a')?.name).toBe('yellow'); // PbI2
    expect(colourName('#bcd8f5')).toEqual({ name: 'blue', modifier: 'pale' });
    expect(colourName('#5a0000')).toEqual({ name: 'red', modifier: 'deep' });
    expect(colourName('#ffc0cb')).toEqual({ name: 'pink', modifier: 'pale' });
    expect(colourName('not a colour')).toBeNull();
  });

  it('says them in English and Japanese', async () => {
    const i18n = createI18n('en');
    expect(colourWords('#bcd8f5', i18n.t)).toBe('pale blue');
    expect(colourWords('#5a0000', i18n.t)).toBe('deep red');
    await i18n.setLanguage('ja');
    expect(colourWords('#bcd8f5', i18n.t)).toBe('淡い青色');
    expect(colourWords('#ffffff', i18n.t)).toBe('無色');
  });
});
