// What a kind of apparatus is to the screen reader: a module (src/ui/apparatus/<kind>.ts, named
// as the kind's model folder src/lab/apparatus/<kind>/) that says what is particular to the
// kind's objects — a stopcock's opening, a funnel's seat, a solid's melt — in the label of each
// object (the bench list, the I key, the scene summary) and in the summary's closing sentences.
// It reads the model's typed report and parts; it writes nothing. Access appends what the
// registered kinds say (registry.ts) to the labels it builds for every object.

import type { LabModel } from '../../lab/lab-model';
import type { LabReport } from '../../lab/report';

/** a locale key and its values → text (I18n's t) */
export type Translate = (key: string, values?: Record<string, string | number>) => string;

export interface ApparatusDescriptionContext {
  readonly model: LabModel;
  readonly t: Translate;
  /** the display name of an object in the current language */
  nameOf(id: string): string;
}

/** A kind's descriptions on one bench. */
export interface ApparatusDescriptionPart {
  /** what the kind adds to one object's label after its contents, from the latest report (null until the first); '' or null: nothing */
  state?(id: string, report: LabReport | null): string | null;
  /** whether an object's label says what it stands over, and what that glass holds, even while nobody moves it (a burette over its flask) */
  saysWhatIsUnder?(id: string): boolean;
  /** the kind's sentence at the end of the scene summary, or null */
  summary?(report: LabReport): string | null;
  /** the sound the kind makes now, to caption (a key under `caption.`: 'tap'), or null */
  sound?(): string | null;
}

export interface ApparatusDescription {
  /** the model kind's name */
  readonly name: string;
  build(ctx: ApparatusDescriptionContext): ApparatusDescriptionPart | null;
}
