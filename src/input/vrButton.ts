// The Enter VR button: offers `immersive-vr` with `local-floor` and optional hand tracking.
// Styled by the app's CSS (class names only; no inline style), so it runs under a strict CSP.

import type { WebGLRenderer } from 'three';
import type { I18n } from '../i18n/index';

export const SESSION_INIT: XRSessionInit = { optionalFeatures: ['local-floor', 'bounded-floor', 'hand-tracking'] };

export function vrButton(renderer: WebGLRenderer, onSession: (s: XRSession | null) => void, i18n: I18n): HTMLButtonElement {
  const b = document.createElement('button');
  b.id = 'enter-vr';
  b.className = 'vr-button';
  b.disabled = true;
  // the button's state as a locale key (vr.*), redrawn on a language switch
  let state = 'unavailable';
  const show = (k: string) => {
    state = k;
    b.textContent = i18n.t(`vr.${k}`);
  };
  show('unavailable');
  i18n.onChange(() => show(state));
  let session: XRSession | null = null;
  const xr = navigator.xr;
  if (!xr) return b;
  xr.isSessionSupported('immersive-vr')
    .then((ok) => {
      if (!ok) return;
      b.disabled = false;
      show('enter');
    })
    .catch(() => undefined);
  b.addEventListener('click', async () => {
    if (session) {
      await session.end();
      return;
    }
    try {
      const s = await xr.requestSession('immersive-vr', SESSION_INIT);
      session = s;
      s.addEventListener('end', () => {
        session = null;
        show('enter');
        onSession(null);
      });
      await renderer.xr.setSession(s);
      show('exit');
      onSession(s);
    } catch (err) {
      show('failed');
      console.warn('VR session failed', err);
    }
  });
  return b;
}
