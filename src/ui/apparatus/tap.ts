// The sink's tap: the scene summary ends saying whether it runs.

import type { ApparatusDescription } from './kind';

export const tapDescription: ApparatusDescription = {
  name: 'tap',
  build: ({ model, t }) => ({ summary: () => t(model.tapOn ? 'a11y.tapOn' : 'a11y.tapOff') }),
};
