// When a single-key shortcut may fire (WCAG 2.1.4): never while focus is in an
// editable field (text, number, select, contenteditable) or a dialog, never with Ctrl, Alt or
// Meta held, never for a key another control already handled, and not at all when the learner
// turned shortcuts off in the preferences.

/** An element that takes typed text or its own arrow and space keys. */
export function isEditable(target: EventTarget | null): boolean {
  if (typeof Element === 'undefined' || !(target instanceof Element)) return false;
  if (target.closest('[contenteditable=""], [contenteditable="true"], dialog, [role="dialog"]')) return true;
  const tag = target.tagName;
  return tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT';
}

export function shortcutAllowed(e: KeyboardEvent, enabled: boolean): boolean {
  if (!enabled || e.defaultPrevented) return false;
  if (e.ctrlKey || e.altKey || e.metaKey) return false;
  return !isEditable(e.target);
}
