// The registry: the kinds of apparatus a lab model is built from, one line each, and the step
// order, declared once. Each line is a kind and the phases of a fixed step it runs in; within a
// phase the kinds run in the order of these lines. A step is the driver's inputs, then the
// 'before-world' kinds, the world's step, the 'after-world' kinds, the chemistry's step, the
// 'after-chemistry' kinds. The same order lays out a snapshot's shares. A bench with extra kinds
// passes its own lines (LabModel's `kinds` option: [...DEFAULT_KINDS, [mine, ['after-world']]]).

import { burettes } from './burette/index';
import { dispensers } from './dispensers/index';
import { funnels } from './funnel/index';
import { gas } from './gas/index';
import { hotplates } from './hotplate/index';
import { instruments } from './instruments/index';
import type { KindLine } from './kind';
import { pipettes } from './pipette/index';
import { solids } from './solids/index';
import { tap } from './tap/index';
import { volFlasks } from './vol-flask/index';

export const DEFAULT_KINDS: readonly KindLine[] = [
  [dispensers, ['before-world']],
  [tap],
  [burettes, ['before-world']],
  [funnels, ['before-world']],
  [pipettes, ['before-world']],
  [volFlasks],
  [instruments, ['after-chemistry']],
  [solids],
  [hotplates, ['before-world', 'after-world']],
  [gas],
];
