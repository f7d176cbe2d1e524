// The learner's seed without an LMS: a random id made once per browser and kept in
// IndexedDB, so a learner keeps their own unknowns across reloads and classmates on other
// browsers get others. The notebook shows it, and a teacher can set one with ?seed=.

import type { KeyValueStore } from '../storage/kv';

export const LEARNER_KEY = 'learner:id';

/** This browser's learner id (made and saved the first time); in memory only when storage fails. */
export async function browserLearnerId(kv: KeyValueStore, make: () => string = () => crypto.randomUUID()): Promise<string> {
  try {
    const saved = await kv.get(LEARNER_KEY);
    if (typeof saved === 'string' && /^[0-9a-f-]{36}$/.test(saved)) return saved;
    const id = make();
    await kv.put(LEARNER_KEY, id);
    return id;
  } catch {
    return make();
  }
}
