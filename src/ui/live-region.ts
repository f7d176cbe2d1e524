// The polite live region: what happened on the bench, said to a screen reader.
// Messages are rate-limited: at most one update every `minGapMs`, pending messages joined,
// and a message with a key replaces an unsaid one with the same key (a pour's "tilted 40°"
// says the latest angle once, not fifty times). The region keeps the last text until the next.

import { el, type Mounted } from './dom';

export interface LiveRegion extends Mounted {
  say(text: string, key?: string): void;
  /** says what is pending now (the scene summary on demand) */
  flush(): void;
}

/** Messages as one update: each that does not end a sentence gets the language's full stop, then the next (a space after '.', none after '。'). */
function joinSentences(texts: readonly string[], fullStop = '.'): string {
  const gap = fullStop === '。' ? '' : ' ';
  return texts.map((t, i) => (i < texts.length - 1 && !/[.。!?！？]$/.test(t) ? t + fullStop : t)).join(gap);
}

/**
 * `onSaid`: told each text as the region says it (self-voicing speaks the same, at the same
 * pace); `fullStop`: the language's, between joined messages ('.' by default, '。' in Japanese).
 */
export function mountLiveRegion(parent: HTMLElement, opts: { minGapMs?: number; now?: () => number; onSaid?: (text: string) => void; fullStop?: () => string } = {}): LiveRegion {
  const gap = opts.minGapMs ?? 1200;
  const now = opts.now ?? (() => performance.now());
  const root = el('div', 'sr-only live-region');
  root.id = 'live-region';
  root.setAttribute('role', 'status');
  root.setAttribute('aria-live', 'polite');
  root.setAttribute('aria-atomic', 'true');
  parent.appendChild(root);
  const pending: { text: string; key?: string }[] = [];
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const flush = () => {
    timer = null;
    if (pending.length === 0) return;
    const text = joinSentences(pending.map((m) => m.text), opts.fullStop?.());
    pending.length = 0;
    last = now();
    // a repeated message is still spoken: the text node is replaced
    root.textContent = '';
    root.textContent = text;
    opts.onSaid?.(text);
  };
  const schedule = () => {
    if (timer !== null) return;
    const wait = Math.max(0, last + gap - now());
    timer = setTimeout(flush, wait);
  };
  return {
    root,
    say(text, key) {
      if (!text) return;
      if (key !== undefined) {
        const i = pending.findIndex((m) => m.key === key);
        if (i >= 0) pending.splice(i, 1);
      }
      pending.push(key === undefined ? { text } : { text, key });
      if (pending.length > 6) pending.shift();
      schedule();
    },
    flush() {
      if (timer !== null) clearTimeout(timer);
      flush();
    },
    update() {},
    destroy() {
      if (timer !== null) clearTimeout(timer);
      root.remove();
    },
  };
}
