// A funnel standing in a burette's top (or another glass's neck): its label says where.

import type { ApparatusDescription } from './kind';

export const funnelDescription: ApparatusDescription = {
  name: 'funnels',
  build: ({ t, nameOf }) => ({
    state: (id, r) => {
      const seat = r?.containers[id]?.stands_in;
      return seat ? t('a11y.standsIn', { target: nameOf(seat) }) : null;
    },
  }),
};
