// The screen reader's registry: one line per kind of apparatus with descriptions of its own, in
// the order their words join an object's label and the summary's end. A kind's name is its
// model kind's (src/lab/apparatus/registry.ts). Adding a kind: its module beside this file and a line.

import { buretteDescription } from './burette';
import { funnelDescription } from './funnel';
import type { ApparatusDescription } from './kind';
import { solidsDescription } from './solids';
import { tapDescription } from './tap';

export const DEFAULT_DESCRIPTIONS: readonly ApparatusDescription[] = [funnelDescription, solidsDescription, buretteDescription, tapDescription];
