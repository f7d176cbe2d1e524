// The kinds of apparatus above the model, composed: for each kind on the bench, its view part
// (src/view/apparatus: what it draws), its input part (src/input/apparatus: its controls, XR
// tools, keys and HUD buttons, handed what its view part drew) and its description part
// (src/ui/apparatus: its words in the labels and the summary), each from its layer's registry
// and built with a narrow context; their per-frame work runs from one loop. A kind is matched
// by its model kind's name, and a layer's line for a kind the bench is not built with is skipped.

import type { ApparatusKeyContext, ApparatusKeys, ApparatusInput, ApparatusInputContext, ApparatusInputPart, KindKeyboardHooks } from '../input/apparatus/kind';
import { DEFAULT_INPUTS } from '../input/apparatus/registry';
import type { XRToolActions } from '../input/xr-tools';
import type { LabModel } from '../lab/lab-model';
import type { LabReport } from '../lab/report';
import type { ApparatusDescription, ApparatusDescriptionContext, ApparatusDescriptionPart } from '../ui/apparatus/kind';
import { DEFAULT_DESCRIPTIONS } from '../ui/apparatus/registry';
import type { ApparatusScene, ApparatusView, ApparatusViewFrame, ApparatusViewPart } from '../view/apparatus/kind';
import { DEFAULT_VIEWS } from '../view/apparatus/registry';
import type { GasView } from '../view/bubbles-view';
import type { ApparatusPorts } from './lab-ports';

/** Each layer's lines (a bench with an extra kind passes [...DEFAULT_VIEWS, mine], …). */
export interface ApparatusRegistries {
  readonly views: readonly ApparatusView[];
  readonly inputs: readonly ApparatusInput[];
  readonly descriptions: readonly ApparatusDescription[];
}

export const DEFAULT_REGISTRIES: ApparatusRegistries = { views: DEFAULT_VIEWS, inputs: DEFAULT_INPUTS, descriptions: DEFAULT_DESCRIPTIONS };

/** Is the bench built with this kind (LabModel.apparatus throws for one it is not)? */
function onBench(model: LabModel, name: string): boolean {
  try {
    model.apparatus(name);
    return true;
  } catch {
    return false;
  }
}

export class ApparatusParts implements ApparatusPorts {
  /** what each kind's view part drew, by kind name */
  private readonly drawn = new Map<string, ApparatusViewPart>();
  private readonly inputs: ApparatusInputPart[] = [];
  private readonly descriptions: ApparatusDescriptionPart[] = [];
  /** the per-frame work, in the order it runs: the view parts' syncs, then the input parts' frames */
  private readonly perFrame: ((f: ApparatusViewFrame) => void)[] = [];

  /**
   * Builds the parts: the views into `scene`, then the inputs (none when `input` is null: a headless
   * bench), handed what their kind drew, then the descriptions.
   */
  constructor(
    model: LabModel,
    scene: ApparatusScene,
    input: ApparatusInputContext | null,
    describe: ApparatusDescriptionContext,
    registries: ApparatusRegistries = DEFAULT_REGISTRIES,
    /** the chemistry's displays when `model` is a replica of the model on the worker */
    displays: GasView | null = null,
  ) {
    for (const v of registries.views) {
      if (!onBench(model, v.name)) continue;
      const part = v.build({ model, scene, displays });
      if (!part) continue;
      this.drawn.set(v.name, part);
      if (part.sync) this.perFrame.push((f) => part.sync?.(f));
    }
    if (input)
      for (const i of registries.inputs) {
        if (!onBench(model, i.name)) continue;
        const part = i.build(input, this.drawn.get(i.name));
        if (!part) continue;
        this.inputs.push(part);
        if (part.frame) this.perFrame.push(() => part.frame?.());
      }
    for (const d of registries.descriptions) {
      if (!onBench(model, d.name)) continue;
      const part = d.build(describe);
      if (part) this.descriptions.push(part);
    }
  }

  /** What a kind's view part drew (undefined: the kind drew nothing). */
  drawnOf<P extends ApparatusViewPart>(name: string): P | undefined {
    return this.drawn.get(name) as P | undefined;
  }

  /** Per frame, after the model's advance and the view's own sync: every kind's, from one loop. */
  sync(frame: ApparatusViewFrame): void {
    for (const f of this.perFrame) f(frame);
  }

  /** The XR tools' actions: what each kind gives them; a tool no kind gives has nothing to work. */
  xrTools(): XRToolActions {
    const a: XRToolActions = { stopcocks: [], openOf: () => 0, setOpen: () => undefined, pipetteOf: () => null, setSuction: () => undefined, invert: () => false };
    for (const p of this.inputs) if (p.xr) Object.assign(a, p.xr);
    return a;
  }

  /** The kinds' keys, built with access's live region: a key on a bench-list item, and the keyboard's hooks. */
  keys(ctx: ApparatusKeyContext): Required<ApparatusKeys> {
    const own = this.inputs.map((p) => p.keys?.(ctx)).filter((k): k is ApparatusKeys => !!k);
    const keyboard: KindKeyboardHooks = {};
    for (const k of own) Object.assign(keyboard, k.keyboard);
    const handlers = own.map((k) => k.key).filter((k): k is NonNullable<ApparatusKeys['key']> => k !== undefined);
    return { key: (id, e) => handlers.some((h) => h(id, e)), keyboard };
  }

  /** What the kinds add to one object's label, in registry order. */
  state(id: string, report: LabReport | null): string[] {
    return this.words((d) => d.state?.(id, report));
  }

  /** Whether a kind says what this object stands over even while nobody moves it. */
  saysWhatIsUnder(id: string): boolean {
    return this.descriptions.some((d) => d.saysWhatIsUnder?.(id) ?? false);
  }

  /** The sounds the kinds make now, to caption (keys under `caption.`). */
  sounds(): string[] {
    return this.words((d) => d.sound?.());
  }

  /** The kinds' closing sentences of the scene summary. */
  summary(report: LabReport): string[] {
    return this.words((d) => d.summary?.(report));
  }

  /** What each kind's description part says, in registry order; nothing, '' or null: left out. */
  private words(say: (d: ApparatusDescriptionPart) => string | null | undefined): string[] {
    const out: string[] = [];
    for (const d of this.descriptions) {
      const s = say(d);
      if (s) out.push(s);
    }
    return out;
  }
}
