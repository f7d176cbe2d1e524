// The keyboard's keys in words: one list, shown in Help and in the lesson panel,
// so every key is listed where a learner looks (locale keys keys.<id>.key / .action).

import { el } from './dom';

export const KEYBOARD_KEYS = ['focus', 'pick', 'move', 'nudge', 'tilt', 'turn', 'drop', 'stir', 'wash', 'stopcock', 'pipette', 'instruments', 'describe', 'back', 'faucet', 'reset', 'help'] as const;

/** A definition list of the keys in the current language. */
export function keyList(t: (key: string) => string, cls = 'key-list'): HTMLDListElement {
  const list = el('dl', cls);
  for (const k of KEYBOARD_KEYS) list.append(el('dt', '', t(`keys.${k}.key`)), el('dd', '', t(`keys.${k}.action`)));
  return list;
}
