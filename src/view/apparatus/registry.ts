// The view's registry: one line per kind of apparatus that draws something of its own, in the
// order they are built and synced each frame. A kind's name is its model kind's
// (src/lab/apparatus/registry.ts); a kind without a line here draws nothing of its own (its
// glasses are drawn as every glass is). Adding a kind: its module beside this file and a line.

import { buretteView } from './burette';
import { gasView } from './gas';
import { hotplateView } from './hotplate';
import { instrumentsView } from './instruments';
import type { ApparatusView } from './kind';
import { solidsView } from './solids';
import { volFlaskView } from './vol-flask';

export const DEFAULT_VIEWS: readonly ApparatusView[] = [volFlaskView, buretteView, gasView, instrumentsView, solidsView, hotplateView];
