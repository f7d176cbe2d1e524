// A lesson question as an xAPI cmi.interaction (xAPI 1.0.3
// §2.4.4.1 Interaction Activities): the choices with their texts, and the correct-responses
// pattern for this learner — the choice id, or the numeric range "min[:]max" that the player
// accepts around the learner's own unknown (its tolerance included).

import type { LessonPlayer } from '../lesson/lesson-player';
import type { QuestionData } from '../lesson/schema';
import type { InteractionDetail } from './statements';

const lang = (t: { ja: string; en: string }) => ({ 'ja-JP': t.ja, 'en-US': t.en });

export function interactionDetail(player: LessonPlayer, q: QuestionData): InteractionDetail {
  if (q.kind === 'choice') return { choices: q.choices.map((c) => ({ id: c.id, description: lang(c.text) })), correctResponsesPattern: [q.answer] };
  const a = player.expected(q) as number;
  const tol = Math.max(q.tolerance.abs ?? 0, (q.tolerance.rel ?? 0) * Math.abs(a));
  const r = (x: number) => String(Math.round(x * 1e9) / 1e9);
  return { correctResponsesPattern: [tol > 0 ? `${r(a - tol)}[:]${r(a + tol)}` : r(a)] };
}
