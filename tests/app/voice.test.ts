// Self-voicing (src/app/sound/voice.ts) against a stand-in for the browser's speech engine:
// silent unless the preference is on and a VR session runs; each utterance in the app's
// language at the learner's rate and volume; a question cuts off what was being said; B/Y's
// stop and repeat; a backlog of bench events gives way to the newest.

import { describe, expect, it } from 'vitest';
import { type SpeechEngine, Voice, type VoicePrefs } from '../../src/app/sound/voice';

class FakeEngine implements SpeechEngine {
  readonly said: { text: string; lang: string; rate: number; volume: number }[] = [];
  queue: { text: string; onend: (() => void) | null }[] = [];
  cancels = 0;
  get speaking(): boolean {
    return this.queue.length > 0;
  }
  speak(u: SpeechSynthesisUtterance): void {
    this.said.push({ text: u.text, lang: u.lang, rate: u.rate, volume: u.volume });
    this.queue.push({ text: u.text, onend: u.onend as (() => void) | null });
  }
  cancel(): void {
    this.cancels++;
    this.queue = [];
  }
  /** the engine finishes what it is saying */
  finish(): void {
    this.queue.shift()?.onend?.();
  }
}

function utterance(text: string): SpeechSynthesisUtterance {
  return { text, lang: '', rate: 1, volume: 1, onend: null, onerror: null } as unknown as SpeechSynthesisUtterance;
}

function setup(p: Partial<VoicePrefs> = {}, lang = 'en') {
  const prefs: VoicePrefs = { selfVoicing: true, speechRate: 1, volume: 0.6, ...p };
  const state = { presenting: true, lang };
  const engine = new FakeEngine();
  const voice = new Voice({ get: () => prefs }, () => state.lang, () => state.presenting, engine, utterance);
  return { voice, engine, prefs, state };
}

describe('self-voicing', () => {
  it('speaks only with the preference on, in a VR session', () => {
    const { voice, engine, prefs, state } = setup({ selfVoicing: false });
    voice.say('poured 40 mL into Beaker 100 mL');
    expect(engine.said).toEqual([]);
    prefs.selfVoicing = true;
    state.presenting = false;
    voice.say('poured 40 mL into Beaker 100 mL');
    expect(engine.said).toEqual([]);
    state.presenting = true;
    voice.say('poured 40 mL into Beaker 100 mL');
    expect(engine.said.map((u) => u.text)).toEqual(['poured 40 mL into Beaker 100 mL']);
    expect(new Voice({ get: () => prefs }, () => 'en', () => true, null).active).toBe(false);
  });

  it("uses the app's language, the speech rate and the volume the learner set", () => {
    const { voice, engine, state } = setup({ speechRate: 1.4, volume: 0.3 }, 'ja');
    voice.say('ビーカーに注ぎました');
    state.lang = 'en';
    voice.say('poured');
    expect(engine.said).toEqual([
      { text: 'ビーカーに注ぎました', lang: 'ja-JP', rate: 1.4, volume: 0.3 },
      { text: 'poured', lang: 'en-GB', rate: 1.4, volume: 0.3 },
    ]);
  });

  it('queues bench events, and a question cuts in', () => {
    const { voice, engine } = setup();
    voice.say('pouring into Beaker 100 mL');
    voice.say('Beaker 100 mL: the solution turned blue');
    expect(engine.cancels).toBe(0);
    expect(engine.queue.map((q) => q.text)).toEqual(['pouring into Beaker 100 mL', 'Beaker 100 mL: the solution turned blue']);
    voice.sayNow('Beaker 250 mL, 150 mL, blue, pH 4.1, squeeze to lift it; turn your wrist to pour');
    expect(engine.cancels).toBe(1);
    expect(engine.queue.map((q) => q.text)).toEqual(['Beaker 250 mL, 150 mL, blue, pH 4.1, squeeze to lift it; turn your wrist to pour']);
  });

  it('stops, and says the last thing again', () => {
    const { voice, engine } = setup();
    voice.say('poured 40 mL into Beaker 100 mL');
    voice.stop();
    expect(engine.speaking).toBe(false);
    voice.repeat();
    expect(engine.queue.map((q) => q.text)).toEqual(['poured 40 mL into Beaker 100 mL']);
    expect(engine.said).toHaveLength(2);
  });

  it('gives way to the newest event when the lab talks faster than it can be said', () => {
    const { voice, engine } = setup();
    voice.say('one');
    voice.say('two');
    voice.say('three'); // two unsaid already: the backlog goes
    expect(engine.queue.map((q) => q.text)).toEqual(['three']);
    engine.finish();
    voice.say('four');
    voice.say('five');
    expect(engine.queue.map((q) => q.text)).toEqual(['four', 'five']);
  });
});
