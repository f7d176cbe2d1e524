// Self-voicing: the lab speaks for itself in a VR session, where no screen reader can read the
// page (W3C XR Accessibility User Requirements: self-voicing where no screen reader exists;
// PhET's Voicing). It says what the live region says, with the live region's priorities and
// rate limits (src/ui/live-region.ts: the pour, a colour change, a precipitate, a spill), what
// a controller's ray points at when the learner asks (src/app/access.ts), and the lesson's
// checks as they pass (src/app/lesson-ui.ts). Through the browser's speech synthesis, in the
// app's language, at the volume and speech rate the learner set; the learner can stop it and
// hear the last thing again. Off outside a session and when the preference is off.

/** The part of the browser's SpeechSynthesis this uses (a test hands in its own). */
export interface SpeechEngine {
  speak(u: SpeechSynthesisUtterance): void;
  cancel(): void;
  readonly speaking: boolean;
}

export interface VoicePrefs {
  selfVoicing: boolean;
  /** 0.5–2, the engine's rate (1: its normal speed) */
  speechRate: number;
  /** 0–1 */
  volume: number;
}

/** BCP 47 tags the engines know a voice for */
const SPEECH_LANG: Record<string, string> = { ja: 'ja-JP', en: 'en-GB' };
/** past this many unsaid utterances, the queue is dropped for the newest (the lab has moved on) */
const MAX_QUEUED = 2;

export class Voice {
  private last = '';
  private queued = 0;

  constructor(
    private readonly prefs: { get(): Readonly<VoicePrefs> },
    private readonly language: () => string,
    private readonly presenting: () => boolean,
    private readonly engine: SpeechEngine | null = typeof speechSynthesis !== 'undefined' ? speechSynthesis : null,
    private readonly utterance: (text: string) => SpeechSynthesisUtterance = (text) => new SpeechSynthesisUtterance(text),
  ) {}

  /** speaking now: the preference is on, a VR session is running and the browser can speak */
  get active(): boolean {
    return this.engine !== null && this.prefs.get().selfVoicing && this.presenting();
  }

  get speaking(): boolean {
    return this.engine?.speaking ?? false;
  }

  /** Said after what is being said (an event on the bench). */
  say(text: string): void {
    this.speak(text, this.queued >= MAX_QUEUED);
  }

  /** Said now, cutting off what was being said (the answer to the learner's own question). */
  sayNow(text: string): void {
    this.speak(text, true);
  }

  stop(): void {
    this.queued = 0;
    this.engine?.cancel();
  }

  /** The last thing said, again. */
  repeat(): void {
    if (this.last) this.speak(this.last, true);
  }

  private speak(text: string, interrupt: boolean): void {
    const engine = this.engine;
    if (!text || !engine || !this.active) return;
    if (interrupt) this.stop();
    const p = this.prefs.get();
    const u = this.utterance(text);
    u.lang = SPEECH_LANG[this.language()] ?? 'en-GB';
    u.rate = Math.max(0.5, Math.min(2, p.speechRate));
    u.volume = Math.max(0, Math.min(1, p.volume));
    const done = () => {
      this.queued = Math.max(0, this.queued - 1);
    };
    u.onend = done;
    u.onerror = done;
    this.queued++;
    this.last = text;
    engine.speak(u);
  }
}
