// The instruments: a click takes a probe into a glass or back, calibrates a meter in the buffer
// its probe is in, dips a strip (src/input/instrument-control.ts); the keys P, K, M, U, G do the
// same from the bench list (src/input/instrument-keys.ts). pH, °C.

import type { InstrumentsViewPart } from '../../view/apparatus/instruments';
import { InstrumentControl } from '../instrument-control';
import { InstrumentKeys } from '../instrument-keys';
import type { ApparatusInput } from './kind';

export const instrumentsInput: ApparatusInput<InstrumentsViewPart> = {
  name: 'instruments',
  build({ model, dom, camera, glassAt, bufferOf }, drawn) {
    const inst = model.instruments;
    const probeIn = (id: string) => (inst.meters.get(id) ?? inst.thermometers.get(id))?.in ?? null;
    if (drawn) {
      new InstrumentControl(dom, camera, drawn.targets, {
        glassAt,
        probeIn,
        setProbe: (id, glass) => void model.setProbe(id, glass),
        calibrate: (id) => {
          const b = bufferOf(inst.meters.get(id)?.in ?? null);
          if (b !== null) model.calibrateMeter(id, b);
        },
        dip: (id, glass) => void model.dip(id, glass),
      });
    }
    return {
      keys: ({ say, t, nameOf, isGlass, colourWords, settled }) => {
        const keys = new InstrumentKeys({
          meter: () => inst.meters.keys().next().value ?? null,
          thermometer: () => inst.thermometers.keys().next().value ?? null,
          strips: () => inst.strips.keys().next().value ?? null,
          probeIn,
          setProbe: (id, glass) => model.setProbe(id, glass),
          bufferOf,
          calibrate: (id, b) => model.calibrateMeter(id, b),
          dip: (id, glass) => model.dip(id, glass),
          meterReading: (id) => {
            const m = model.report().instruments?.ph_meters[id];
            return m ? { pH: m.pH, calibrated: m.calibrated } : null;
          },
          temperature: (id) => model.report().instruments?.thermometers[id]?.temperature_C ?? null,
          strip: (id) => {
            const s = model.report().instruments?.ph_strips[id];
            return s ? { colour: colourWords(s.color), chart_pH: s.chart_pH } : null;
          },
          say,
          settled,
          t,
          nameOf,
          isGlass,
        });
        return { key: (id, e) => keys.key(id, e) };
      },
    };
  },
};
