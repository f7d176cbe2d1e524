// Line breaking for text drawn on a canvas (the VR lesson board): English breaks between
// words, Japanese between characters, as each language is read. Pure: it only measures.

/** The lines of `text` no wider than maxWidth (px) as measured by ctx. */
export function wrapLines(ctx: Pick<CanvasRenderingContext2D, 'measureText'>, text: string, maxWidth: number): string[] {
  const tokens = text.match(/[\u3000-\u9fff\uff00-\uffef]|[^\s\u3000-\u9fff\uff00-\uffef]+\s*|\s+/g) ?? [];
  const lines: string[] = [];
  let cur = '';
  for (const t of tokens) {
    if (cur && ctx.measureText(cur + t).width > maxWidth) {
      lines.push(cur.trimEnd());
      cur = t.trimStart();
    } else cur += t;
  }
  if (cur.trim()) lines.push(cur.trimEnd());
  return lines;
}
