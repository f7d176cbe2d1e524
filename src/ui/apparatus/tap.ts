// The sink's tap: the scene summary ends saying whether it runs, and a running tap is captioned.

import type { ApparatusDescription } from './kind';

export const tapDescription: ApparatusDescription = {
  name: 'tap',
  build: ({ model, t }) => ({ summary: () => t(model.tapOn ? 'a11y.tapOn' : 'a11y.tapOff'), sound: () => (model.tapOn ? 'tap' : null) }),
};
