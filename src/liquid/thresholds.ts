// Thresholds shared by the model, the chemistry and the view, in one place.
// Units: SI (m³).

/** A glass holding less than this is empty: no pH, no liquid drawn, mixedness 1 (1 µL; one drop is 50 µL). */
export const EMPTY_GLASS_M3 = 1e-9;
