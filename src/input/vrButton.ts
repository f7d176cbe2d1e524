// The Enter VR button: offers `immersive-vr` with `local-floor` and optional hand tracking.
// Styled by the app's CSS (class names only; no inline style), so it runs under a strict CSP.

import type { WebGLRenderer } from 'three';

export const SESSION_INIT: XRSessionInit = { optionalFeatures: ['local-floor', 'bounded-floor', 'hand-tracking'] };

export function vrButton(renderer: WebGLRenderer, onSession: (s: XRSession | null) => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.id = 'enter-vr';
  b.className = 'vr-button';
  b.disabled = true;
  b.textContent = 'VR not available';
  let session: XRSession | null = null;
  const xr = navigator.xr;
  if (!xr) return b;
  xr.isSessionSupported('immersive-vr')
    .then((ok) => {
      if (!ok) return;
      b.disabled = false;
      b.textContent = 'Enter VR';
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
        b.textContent = 'Enter VR';
        onSession(null);
      });
      await renderer.xr.setSession(s);
      b.textContent = 'Exit VR';
      onSession(s);
    } catch (err) {
      b.textContent = 'VR failed';
      console.warn('VR session failed', err);
    }
  });
  return b;
}
