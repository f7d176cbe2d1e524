// The Enter VR button says why VR is unavailable: not a secure context (plain http
// on a LAN), no WebXR in the browser; "no headset" comes later from isSessionSupported. Both
// locales carry the three reasons.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { unavailableReason } from '../../src/input/vr-button';

describe('VR button reasons', () => {
  it('names the reason', () => {
    expect(unavailableReason({ isSecureContext: false, xr: {} })).toBe('insecure');
    expect(unavailableReason({ isSecureContext: false, xr: undefined })).toBe('insecure');
    expect(unavailableReason({ isSecureContext: true, xr: undefined })).toBe('noWebxr');
    expect(unavailableReason({ isSecureContext: true, xr: {} })).toBeNull();
  });
  it('has words for each reason in both languages', () => {
    for (const lang of ['en', 'ja']) {
      const vr = JSON.parse(readFileSync(new URL(`../../locales/${lang}.json`, import.meta.url), 'utf8')).vr;
      for (const k of ['insecure', 'noWebxr', 'noHeadset']) expect(typeof vr[k] === 'string' && vr[k].length > 3, `${lang} vr.${k}`).toBe(true);
    }
  });
});
