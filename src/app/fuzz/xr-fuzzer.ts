// Seeded random VR input through IWER (?fuzz with ?xr=emulate): controller poses
// near the glassware (and sometimes anywhere in reach), wrist turns, grip (squeeze), trigger,
// switches between controllers and tracked hands, hand poses and pinches, and the headset's
// pose. IWER turns these into real XRInputSource events and poses, which XRInput reads.

import { Rng } from '../../liquid/math/rng';

interface V3 {
  set(x: number, y: number, z: number): unknown;
}
interface Q4 {
  set(x: number, y: number, z: number, w: number): unknown;
}
interface EmulatedInput {
  position: V3;
  quaternion: Q4;
}
/** The parts of IWER's XRDevice the fuzzer drives. */
export interface EmulatedDevice {
  position: V3;
  quaternion: Q4;
  primaryInputMode: 'controller' | 'hand';
  controllers: Record<'left' | 'right', EmulatedInput & { updateButtonValue(id: string, v: number): void }>;
  hands: Record<'left' | 'right', EmulatedInput & { updatePinchValue(v: number): void }>;
}

export interface XRFuzzTarget {
  readonly ids: readonly string[];
  /** scene position (m) of an object's grab point */
  worldPoint(id: string, dy: number): { x: number; y: number; z: number } | null;
}

const SIDES = ['left', 'right'] as const;

export class XRFuzzer {
  private readonly rng: Rng;
  events = 0;

  constructor(
    private readonly d: EmulatedDevice,
    private readonly t: XRFuzzTarget,
    seed: number,
  ) {
    this.rng = new Rng(seed);
    d.position.set(0, 1.55, 0.05);
    d.quaternion.set(Math.sin(-0.35), 0, 0, Math.cos(-0.35));
  }

  private r(n: number): number {
    return Math.floor(this.rng.next() * n);
  }

  private target(): { x: number; y: number; z: number } {
    if (this.rng.next() < 0.7) {
      const id = this.t.ids[this.r(this.t.ids.length)];
      const p = id ? this.t.worldPoint(id, 0.03 + this.rng.next() * 0.05) : null;
      if (p) return { x: p.x + this.rng.signed() * 0.05, y: p.y + this.rng.signed() * 0.05, z: p.z + this.rng.signed() * 0.05 };
    }
    return { x: this.rng.signed() * 0.8, y: 0.6 + this.rng.next() * 1.2, z: -0.9 + this.rng.next() * 0.9 };
  }

  private turn(q: Q4): void {
    // a random wrist turn up to ~115° about a random horizontal-ish axis
    const a = this.rng.next() * 2;
    const ax = this.rng.signed();
    const az = this.rng.signed();
    const ay = this.rng.signed() * 0.3;
    const n = Math.hypot(ax, ay, az) || 1;
    const s = Math.sin(a / 2) / n;
    q.set(ax * s, ay * s, az * s, Math.cos(a / 2));
  }

  tick(): void {
    this.events++;
    const side = SIDES[this.r(2)];
    const hand = this.d.primaryInputMode === 'hand';
    const input = hand ? this.d.hands[side] : this.d.controllers[side];
    const u = this.rng.next();
    if (u < 0.35) {
      const p = this.target();
      input.position.set(p.x, p.y, p.z);
    } else if (u < 0.55) this.turn(input.quaternion);
    else if (u < 0.75) {
      const v = this.rng.next() < 0.5 ? 1 : 0;
      if (hand) this.d.hands[side].updatePinchValue(v);
      else this.d.controllers[side].updateButtonValue('squeeze', v);
    } else if (u < 0.9) {
      if (!hand) this.d.controllers[side].updateButtonValue('trigger', this.rng.next() < 0.5 ? 1 : 0);
    } else if (u < 0.95) {
      this.d.position.set(this.rng.signed() * 0.3, 1.3 + this.rng.next() * 0.4, this.rng.signed() * 0.3);
    } else {
      this.d.primaryInputMode = hand ? 'controller' : 'hand';
    }
  }

  stop(): void {
    for (const s of SIDES) {
      this.d.controllers[s].updateButtonValue('squeeze', 0);
      this.d.controllers[s].updateButtonValue('trigger', 0);
      this.d.hands[s].updatePinchValue(0);
    }
  }
}
