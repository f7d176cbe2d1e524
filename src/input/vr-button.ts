// The Enter VR button: offers `immersive-vr` with `local-floor` and optional hand tracking.
// When VR cannot start it says why: not a secure context (plain http on a LAN: serve with
// `npm start -- --https --host`), no WebXR in this browser, or no headset. A session granted
// by the previous page (`sessiongranted`, navigating between VR pages) is entered at once.
// Styled by the app's CSS (class names only; no inline style), so it runs under a strict CSP.

import type { WebGLRenderer } from 'three';
import type { I18n } from '../i18n/index';

export const SESSION_INIT: XRSessionInit = { optionalFeatures: ['local-floor', 'bounded-floor', 'hand-tracking'] };

/** Why VR is unavailable here, as a vr.* locale key, or null when WebXR is there to ask. */
export function unavailableReason(env: { isSecureContext: boolean; xr: unknown }): 'insecure' | 'noWebxr' | null {
  if (!env.isSecureContext) return 'insecure';
  if (!env.xr) return 'noWebxr';
  return null;
}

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
  const reason = unavailableReason({ isSecureContext: window.isSecureContext, xr });
  if (reason || !xr) {
    show(reason ?? 'noWebxr');
    return b;
  }
  xr.isSessionSupported('immersive-vr')
    .then((ok) => {
      if (!ok) {
        show('noHeadset');
        return;
      }
      b.disabled = false;
      show('enter');
    })
    .catch(() => show('noHeadset'));
  const start = async () => {
    if (session) return;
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
  };
  b.addEventListener('click', async () => {
    if (session) {
      await session.end();
      return;
    }
    await start();
  });
  // navigating from one VR page to another: the browser grants the session to the new page
  xr.addEventListener('sessiongranted', () => void start());
  return b;
}
