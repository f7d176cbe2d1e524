// The app launched by a cmi5 LMS: the Cmi5Client reads LaunchData and the learner's
// preferences before `initialized` (cmi5 §10, §11); the learner's seed is the registration and
// the actor, so each learner (and each registration) draws their own unknowns; the pass mark is
// the LMS's masteryScore; saved progress comes from the AU's State document. Statements queue in
// IndexedDB per registration; `terminated` goes last, with keepalive on pagehide (cmi5 §9.3.8).

import { LANGUAGES } from '../../i18n/index';
import type { LessonPlayer } from '../../lesson/lesson-player';
import { Cmi5Client } from '../../lms/cmi5-client';
import { parseCmi5Launch } from '../../lms/launch';
import { IndexedDbOutboxStore } from '../../lms/stores';
import type { Actor } from '../../lms/launch';
import type { LmsHooks, LmsLink } from '../lms-link';

/** One learner's id within the LMS: the account, or the mailbox. */
export function actorKey(a: Actor): string {
  return a.account ? `${a.account.homePage}::${a.account.name}` : (a.mbox ?? '');
}

export async function cmi5Link(href: string, hooks: LmsHooks): Promise<LmsLink> {
  const launch = parseCmi5Launch(href);
  let rejected = 0;
  const client = await Cmi5Client.launch(href, {
    kv: hooks.kv,
    store: new IndexedDbOutboxStore(`outbox:${launch.registration}`, (m) => console.warn(`lms: ${m}`)),
    onStatus: (s) => hooks.notify('lms', s.state === 'waiting' ? 'lms.offline' : null),
    onRejected: (_s, error) => {
      rejected++;
      console.warn(`lms: a statement was set aside: ${error}`);
      hooks.notify('lms-rejected', 'lms.rejected', { n: rejected });
    },
  });
  for (const p of client.problems) console.warn(`lms: ${p}`);
  return {
    kind: 'cmi5',
    seed: `${launch.registration}|${actorKey(launch.actor)}`,
    scope: `cmi5:${launch.registration}`,
    language: client.language(LANGUAGES),
    ...(client.masteryScore !== undefined ? { passAt: client.masteryScore } : {}),
    saved: client.saved?.snapshot ?? null,
    readOnly: !client.recordsResults,
    problems: client.problems,
    async connect(player: LessonPlayer | null) {
      await client.initialize();
      if (!player) return;
      client.connect(player);
      // cmi5 §10.2.5 moveOn: tell the learner once they have met what the course asks
      player.subscribe(() => hooks.notify('lms-moveon', client.recordsResults && player.state.finished && client.satisfied ? 'lms.satisfied' : null));
    },
    restarted() {
      // the player's reset event already rewrote the AU state with the fresh start
    },
    leave: () => client.terminateOnPagehide(),
    async exit() {
      await client.terminate();
      await client.outbox.drainAll(5_000).catch(() => undefined);
      return client.returnURL;
    },
  };
}
