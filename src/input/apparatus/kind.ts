// What a kind of apparatus is to the input layer: a module (src/input/apparatus/<kind>.ts, named
// as the kind's model folder src/lab/apparatus/<kind>/) that gives the kind its affordances —
// mouse and touch controls on the canvas, what the XR controllers and hands do with its objects,
// its keys, its HUD buttons — all writing through the model's inputs. The app builds every
// registered kind's part (registry.ts) after the view's, handing it what that kind drew.

import type { Camera } from 'three';
import type { Label } from '../../lab/layout';
import type { LabModel } from '../../lab/lab-model';
import type { Grabbable } from '../grabbables';
import type { KeyboardActions } from '../keyboard-input';
import type { XRToolActions } from '../xr-tools';

export type Translate = (key: string, values?: Record<string, string | number>) => string;

export interface ApparatusInputContext {
  readonly model: LabModel;
  /** the canvas the mouse and touch work on */
  readonly dom: HTMLElement;
  /** the camera the canvas is seen through */
  readonly camera: Camera;
  /** the glass under a client point, or null */
  glassAt(clientX: number, clientY: number): string | null;
  /** the pH of the standard buffer a glass holds alone, or null (a meter is calibrated in it) */
  bufferOf(glass: string | null): number | null;
  /** makes one of the kind's objects a grabbable (the mouse, the hands, the keyboard take it), named by `label` in the current language */
  addGrabbable(g: Omit<Grabbable, 'name' | 'restPosition' | 'restOrientation' | 'held' | 'hovering'>, label: Label): void;
  /** adds a HUD button (the HUD is there from the first frame on, so add them in frame()) */
  addButton(key: string, id: string, onClick: () => void): HTMLButtonElement;
  readonly t: Translate;
}

/** What a kind's keys are handed: the live region and names (access builds them, after the lab). */
export interface ApparatusKeyContext {
  say(text: string, key?: string): void;
  readonly t: Translate;
  nameOf(id: string): string;
  /** is `id` a glass */
  isGlass(id: string): boolean;
  /** a colour (sRGB hex, as the report gives it) in words */
  colourWords(hex: string): string;
  /** resolves once the model has taken the inputs given so far (it may run on another thread): read what they did from its report then */
  settled(): Promise<void>;
}

export type KindKeyboardHooks = Partial<Pick<KeyboardActions, 'stopcockOf' | 'setStopcock' | 'pipetteOf' | 'setSuction'>>;

export interface ApparatusKeys {
  /** a key on a bench-list item while the keyboard holds nothing; true when the kind took it */
  key?(focused: string, e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'altKey' | 'metaKey' | 'repeat'>): boolean;
  /** what the keyboard's own keys ask of the kind's objects (KeyboardInput's hooks) */
  readonly keyboard?: KindKeyboardHooks;
}

export type KindXRTools = Partial<XRToolActions>;

/** A kind's affordances on one bench. */
export interface ApparatusInputPart {
  /** what the XR controllers and hands do with the kind's objects (merged into XRTools' actions) */
  readonly xr?: KindXRTools;
  /** its keys, built once access has its live region */
  keys?(ctx: ApparatusKeyContext): ApparatusKeys;
  /** per frame, after the view parts' syncs (HUD buttons' labels) */
  frame?(): void;
}

export interface ApparatusInput<V = unknown> {
  /** the model kind's name */
  readonly name: string;
  /** the kind's part on this bench; `drawn` is what its view part drew (undefined: none) */
  build(ctx: ApparatusInputContext, drawn: V | undefined): ApparatusInputPart | null;
}
