// The narrow interfaces between the parts the composition root (src/app/lab-app.ts) builds, so no
// part holds another's class: the running lab (src/app/lab.ts) implements LabPorts, which access
// (src/app/access.ts) uses; access implements AccessPart, which the lab's frame calls. Types
// only: this module imports no module of src/app, so nothing here can close an import circle.

import type { I18n } from '../i18n/index';
import type { LabModel } from '../lab/lab-model';
import type { DesktopInput, Opening } from '../input/desktop-input';
import type { Grabbables } from '../input/grabbables';
import type { XRInput } from '../input/xr-input';
import type { ApparatusKeyContext, ApparatusKeys } from '../input/apparatus/kind';
import type { LabReport } from '../lab/report';
import type { LiquidWorld } from '../liquid/world';
import type { LabView } from '../view/lab-view';
import type { Hud } from './hud';
import type { ModelHost } from './model-host/model-host';

/** What access (keyboard, bench list, live region, preferences, sound) reads and drives of the running lab. */
export interface LabPorts {
  readonly model: LabModel;
  /** where the model runs: its drops are heard from there */
  readonly host: Pick<ModelHost, 'onDrop' | 'settled'>;
  readonly world: LiquidWorld;
  readonly i18n: I18n;
  readonly view: LabView;
  readonly grabbables: Grabbables;
  readonly desktop: Pick<DesktopInput, 'release' | 'held' | 'shortcuts'>;
  readonly xr: Pick<XRInput, 'pointer' | 'onButton'>;
  readonly hud: Pick<Hud, 'addButton' | 'readouts'>;
  /** the display name of an object in the current language */
  nameOf(id: string): string;
  /** the openings of upright containers (the rod, the hanging droppers) */
  openings(): readonly Opening[];
  /** the pH of the standard buffer a glass holds alone, or null (a meter is calibrated in it) */
  bufferOf(glass: string | null): number | null;
  /** the object the mouse or a VR hand holds, or null */
  heldId(): string | null;
  /** the kinds of apparatus' keys and words (src/app/apparatus-parts.ts) */
  readonly apparatus: ApparatusPorts;
}

/** What access asks of the kinds of apparatus: their keys, their words in labels and the summary, their sounds' captions. */
export interface ApparatusPorts {
  /** the kinds' keys, built with access's live region */
  keys(ctx: ApparatusKeyContext): Required<ApparatusKeys>;
  /** what the kinds add to one object's label, from the latest report */
  state(id: string, report: LabReport | null): string[];
  /** whether a kind says what this object stands over even while nobody moves it */
  saysWhatIsUnder(id: string): boolean;
  /** the sounds the kinds make now, to caption (keys under `caption.`) */
  sounds(): string[];
  /** the kinds' closing sentences of the scene summary */
  summary(report: LabReport): string[];
}

/** What the lab's frame and its releases call on access. */
export interface AccessPart {
  /** per frame: the keyboard's pose, the focus ring, the live region (dt capped, realDt the wall clock's), s */
  frame(dt: number, realDt: number): void;
  /** what the keyboard holds or the bench list has focused */
  readonly focusedId: string | null;
  /** sets what the keyboard holds down where it is (a VR session starts, the page is hidden) */
  setDown(): void;
  /** lets go of what the keyboard holds (a reset, a restore) */
  release(): void;
}
