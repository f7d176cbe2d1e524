// The LMS layer of the app, loaded by main.ts with a dynamic import() only when the
// page was launched by an LMS (cmi5 parameters, or ?lms=scorm12): the plain lab never downloads
// it. `startLms` returns the LmsLink the app drives (src/app/lms-link.ts).

import type { LmsHooks, LmsLink } from '../lms-link';
import { cmi5Link } from './cmi5-link';
import { scormLink } from './scorm-link';

export type { LmsHooks };

export async function startLms(kind: 'cmi5' | 'scorm12', href: string, hooks: LmsHooks): Promise<LmsLink> {
  return kind === 'cmi5' ? cmi5Link(href, hooks) : scormLink(window, hooks);
}
