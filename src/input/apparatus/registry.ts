// The input layer's registry: one line per kind of apparatus with affordances of its own, in the
// order they are built (a canvas control built earlier sees a pointer first) and their frames
// run. A kind's name is its model kind's (src/lab/apparatus/registry.ts). Adding a kind: its
// module beside this file and a line.

import { buretteInput } from './burette';
import { hotplateInput } from './hotplate';
import { instrumentsInput } from './instruments';
import type { ApparatusInput } from './kind';
import { pipetteInput } from './pipette';
import { solidsInput } from './solids';
import { volFlaskInput } from './vol-flask';

export const DEFAULT_INPUTS: readonly ApparatusInput[] = [instrumentsInput, buretteInput, pipetteInput, volFlaskInput, solidsInput, hotplateInput];
