// The hot plates' heaters: a HUD button per plate steps its setting off → 100 → 200 → 300 °C →
// off (a button: mouse and keyboard alike), labelled with the setting. The buttons come after the
// HUD's own and access's, on the first frame. °C.

import type { ApparatusInput } from './kind';

/** the settings a hot plate's HUD button steps through, °C (null: off) */
export const HOTPLATE_STEPS: readonly (number | null)[] = [null, 100, 200, 300];

export const hotplateInput: ApparatusInput = {
  name: 'hotplates',
  build({ model, addButton, t }) {
    const heaters = model.heaters;
    if (!heaters.plates.size) return null;
    const buttons: [string, HTMLButtonElement][] = [];
    return {
      frame: () => {
        if (!buttons.length)
          for (const id of heaters.plates.keys()) {
            const b = addButton('hud.button.hotplate', `hotplate-${id}`, () => {
              const now = heaters.plates.get(id)?.set_C ?? null;
              const i = HOTPLATE_STEPS.indexOf(now);
              model.setHotplate(id, HOTPLATE_STEPS[(i + 1) % HOTPLATE_STEPS.length]);
            });
            buttons.push([id, b]);
          }
        for (const [id, b] of buttons) {
          const set = heaters.plates.get(id)?.set_C ?? null;
          const label = t('hud.hotplate', { state: set === null ? t('hud.hotplateOff') : `${Math.round(set)} °C` });
          if (b.textContent !== label) b.textContent = label;
        }
      },
    };
  },
};
