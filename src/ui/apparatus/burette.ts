// A burette: its stopcock's opening in its label, and, as it stands on its stand, the flask
// under it and what that holds, so the learner hears the end point come. Opening in %.

import type { ApparatusDescription } from './kind';

export const buretteDescription: ApparatusDescription = {
  name: 'burettes',
  build: ({ model, t }) => ({
    state: (id) => {
      const b = model.burettes.get(id);
      if (!b) return null;
      return b.open > 0 ? t('a11y.stopcockOpenState', { pct: Math.round(b.open * 100) }) : t('a11y.stopcockClosedState');
    },
    saysWhatIsUnder: (id) => model.burettes.has(id),
  }),
};
