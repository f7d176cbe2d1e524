// The automatic quality level (src/view/quality.ts): it steps down while frames run
// over the budget, stops at low, and keeps its level when frames fit.
import { describe, expect, it } from 'vitest';
import { AutoQuality, SETTINGS } from '../../src/view/quality';

describe('AutoQuality', () => {
  it('keeps high when frames fit the budget', () => {
    const a = new AutoQuality();
    for (let i = 0; i < 1000; i++) expect(a.push(10, 13.9)).toBeNull();
    expect(a.level).toBe('high');
  });
  it('steps down to medium then low on slow frames, then stays', () => {
    const a = new AutoQuality();
    const changes: string[] = [];
    for (let i = 0; i < 1000; i++) {
      const c = a.push(40, 13.9);
      if (c) changes.push(c);
    }
    expect(changes).toEqual(['medium', 'low']);
  });
  it('ignores single spikes (the median of 90 frames)', () => {
    const a = new AutoQuality();
    for (let i = 0; i < 600; i++) expect(a.push(i % 10 === 0 ? 100 : 10, 13.9)).toBeNull();
  });
  it('low is cheaper than high in every setting', () => {
    expect(SETTINGS.low.maxPixelRatio).toBeLessThan(SETTINGS.high.maxPixelRatio);
    expect(SETTINGS.low.environment || SETTINGS.low.contactShadows || SETTINGS.low.splashes).toBe(false);
  });
});
