// Captions of the lab's sounds (W3C XR Accessibility User Requirements: captions of important
// sounds): what the lab's sound plays, or would play with sound off — a pour, a drop, fizzing,
// stirring, a glass set down, a stopcock, the tap (its kind says so: src/ui/apparatus/tap.ts),
// a spill — each kept on for a moment after it
// was last heard, so a drop that lasts 80 ms is still read. LabSound tells it; the view's
// caption strip in VR shows it (src/view/caption-board.ts). Times: ms of the page's clock.

const SOUND_KINDS = ['pour', 'drop', 'fizz', 'stir', 'clink', 'stopcock', 'tap', 'spill'] as const;
export type SoundKind = (typeof SOUND_KINDS)[number];

export function isSoundKind(k: string): k is SoundKind {
  return (SOUND_KINDS as readonly string[]).includes(k);
}

/** how long a caption stays after its sound was last heard, ms */
const CAPTION_HOLD_MS = 1500;

export class SoundCaptions {
  private readonly until = new Map<SoundKind, number>();

  constructor(private readonly now: () => number = () => performance.now()) {}

  /** `kind` is heard now (a continuous sound: every report it plays in). */
  heard(kind: SoundKind): void {
    this.until.set(kind, this.now() + CAPTION_HOLD_MS);
  }

  /** The sounds to caption now, in SOUND_KINDS' order. */
  current(): SoundKind[] {
    const t = this.now();
    return SOUND_KINDS.filter((k) => (this.until.get(k) ?? Number.NEGATIVE_INFINITY) > t);
  }
}
