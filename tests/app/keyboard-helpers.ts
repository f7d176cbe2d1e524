// Shared by the keyboard tests on the real lab model: a key event, and frames of the app's loop.
import type { Grabbables } from '../../src/input/grabbables';
import type { KeyboardInput } from '../../src/input/keyboard-input';
import type { LabModel } from '../../src/lab/lab-model';

export const key = (k: string, shiftKey = false) => ({ key: k, shiftKey, ctrlKey: false, altKey: false, metaKey: false, repeat: false });

/** `seconds` of frames at 60 Hz: the keyboard's pose, then the model's step, then poses read back. */
export function frames(model: LabModel, g: Grabbables, kb: KeyboardInput, seconds: number): void {
  for (let i = 0; i < Math.round(seconds * 60); i++) {
    kb.update(1 / 60);
    model.advance(1 / 60);
    g.syncFrom();
  }
}
