#!/usr/bin/env python3
"""Colours of measured absorption spectra, for the colour tests ("Truer colours").

Writes tests/fixtures/chem/colour-reference.json; with --fit, prints the Gaussian-in-energy
band fits that src/chem/data/spectra.ts carries for MnO4- and Cu2+ (rounded there).

Needs:  python3 -m venv artifacts/colour-venv
        artifacts/colour-venv/bin/pip install colour-science==0.4.7 scipy   (scipy: --fit only)
Run by hand from the repo root:  artifacts/colour-venv/bin/python scripts/golden/colour_reference.py [--fit]
The tests read the JSON only; they never need Python.

Reference spectra (molar absorptivity, L mol-1 cm-1, 380-780 nm every 5 nm, sampled from
1 nm data): the aqueous KMnO4 and CuSO4 spectra measured by Julia Chamberlain (University of
Colorado Boulder) for the PhET "Beer's Law Lab" simulation, published with it (repository
phetsims/beers-law-lab, MolarAbsorptivityData: POTASSIUM_PERMANGANATE, COPPER_SULFATE).
KMnO4: maxima 525 and 544 nm (1983, 1997), shoulders near 507 and 566 nm (the vibronic
progression of the 1T2 <- 1A1 charge-transfer band), minimum 238 at 425 nm, the rising edge
of the near-UV band below 400 nm, and a tail of ~190 at 620 nm falling to ~17 at 780 nm.
CuSO4: the blue edge of the Cu2+ d-d band (9.6 at 780 nm, maximum beyond), ~0.05 at 500 nm.

For each case the colour of the *measured* spectrum: T = 10^(-eps c l), XYZ by integration
against the tabulated CIE 1931 2 deg CMFs under tabulated D65 (Y of white = 1), CIELAB
(D65 white of the same integration), as the tests compute it from the model's spectra.
Also CIEDE2000 for pairs of those Lab values, so the tests' own Delta E 2000 is checked
against colour-science's.
"""
import json
import os
import sys

import colour
import numpy as np

WL = np.arange(380, 781, 5, dtype=float)

KMNO4 = [
    432.81, 460.95, 429.6, 375.32, 317.87, 285.7, 260.64, 245.65, 240.1, 238.28, 239.76, 247.81,
    268.71, 308.57, 350.1, 401.44, 474.31, 547.11, 641.08, 742.29, 897.86, 1031.35, 1146.33,
    1304.37, 1472.36, 1630.9, 1678.26, 1745.51, 1901.4, 1982.74, 1919.14, 1882.48, 1948.19,
    1994.1, 1808.55, 1504.22, 1326.49, 1266.7, 1142.1, 896.92, 620.21, 428.29, 313.88, 263.89,
    241.78, 222.01, 207.65, 197.31, 191.75, 180.69, 173.12, 163.51, 152.85, 142.07, 134.7,
    127.43, 119.41, 112.22, 105.38, 100.83, 95.339, 90.381, 84.342, 78.225, 73.059, 67.006,
    62.68, 58.696, 51.89, 45.304, 41.123, 37.225, 34.306, 30.803, 28.63, 24.295, 21.702, 19.79,
    17.128, 16.562, 17.269,
]
CUSO4 = [
    0.23, 0.22, 0.18, 0.18, 0.16, 0.14, 0.14, 0.13, 0.13, 0.11, 0.11, 0.09, 0.09, 0.11, 0.09,
    0.09, 0.09, 0.09, 0.07, 0.07, 0.07, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05,
    0.05, 0.05, 0.07, 0.07, 0.07, 0.09, 0.09, 0.11, 0.11, 0.14, 0.16, 0.18, 0.23, 0.29, 0.35,
    0.34, 0.4, 0.45, 0.51, 0.58, 0.67, 0.76, 0.87, 0.99, 1.12, 1.26, 1.43, 1.63, 1.84, 2.06,
    2.29, 2.55, 2.84, 3.13, 3.45, 3.79, 4.16, 4.52, 4.91, 5.29, 5.71, 6.11, 6.52, 6.96, 7.35,
    7.75, 8.15, 8.55, 8.92, 9.27, 9.61,
]
SPECTRA = {"KMnO4": KMNO4, "CuSO4": CUSO4}
# (stock, conc mol/L, path cm): three decades of permanganate at 1 cm, and copper sulfate
# from the dilute to the bench's 0.5 M through 1 and 5 cm.
CASES = [
    ("KMnO4", 1e-4, 1.0),
    ("KMnO4", 1e-3, 1.0),
    ("KMnO4", 1e-2, 1.0),
    ("CuSO4", 0.1, 1.0),
    ("CuSO4", 0.1, 5.0),
    ("CuSO4", 0.5, 5.0),
]


def gauss_energy(wl, lam_max, fwhm_cm1, eps):
    nu, nu0 = 1e7 / wl, 1e7 / lam_max
    return eps * np.exp(-4 * np.log(2) * ((nu - nu0) / fwhm_cm1) ** 2)


def fit():
    from scipy.optimize import least_squares

    k = np.array(KMNO4)
    n = 5  # vibronic members: nu00 + i * spacing, one common width

    def mn_bands(p):
        nu00, d, w = p[:3]
        out = [(1e7 / (nu00 + i * d), w, p[3 + i]) for i in range(n)]
        rest = p[3 + n:]
        for i in range(0, len(rest), 3):
            out.append((1e7 / rest[i], rest[i + 1], rest[i + 2]))
        return out

    def mn(p):
        return sum(gauss_energy(WL, *b) for b in mn_bands(p))

    # progression; the broad envelope under it; the near-UV band; the red tail
    p0 = [17650, 700, 900] + [700, 1200, 1000, 600, 200] + [18600, 3000, 600, 29000, 6000, 450, 15500, 3000, 40]
    lo = [17000, 500, 300] + [0] * n + [17000, 1500, 0, 25000, 2000, 0, 13000, 1000, 0]
    hi = [18200, 900, 1500] + [5000] * n + [20500, 9000, 3000, 33000, 12000, 3000, 17000, 8000, 500]
    r = least_squares(lambda p: mn(p) - k, p0, bounds=(lo, hi))
    print("MnO4- (Gaussians in energy: lambdaMax nm, fwhm cm-1, eps):")
    for lam, w, a in mn_bands(r.x):
        print(f"  e({lam:.1f}, {w:.0f}, {a:.0f}),")
    print(f"  rms {np.sqrt(np.mean((mn(r.x) - k) ** 2)):.1f} of peak {k.max():.0f}")

    c = np.array(CUSO4)

    def cu(p):
        return (gauss_energy(WL, 810, p[0], p[1]) + gauss_energy(WL, 1e7 / p[2], p[3], p[4])
                + gauss_energy(WL, 250, p[5], p[6]))

    # the d-d band: its maximum (beyond the data) held at the literature 810 nm, a second
    # component on its blue side (the unresolved higher d-d components, 13000-17000 cm-1),
    # and the visible edge of the UV charge-transfer band (centre held at 250 nm); residuals
    # relative (/ sqrt(eps + 0.05)) so that the 560-680 nm edge, which gives the blue, counts
    r = least_squares(lambda p: (cu(p) - c) / np.sqrt(c + 0.05), [3500, 10, 14500, 3000, 1, 10000, 1],
                      bounds=([1500, 3, 13000, 1000, 0, 3000, 0], [9000, 30, 17000, 6000, 10, 15000, 1e4]))
    p = r.x
    print("Cu2+ (Gaussians in energy):")
    print(f"  e(810, {p[0]:.0f}, {p[1]:.2f}), e({1e7 / p[2]:.1f}, {p[3]:.0f}, {p[4]:.2f}), e(250, {p[5]:.0f}, {p[6]:.2f})")
    print(f"  rms {np.sqrt(np.mean((cu(p) - c) ** 2)):.3f}")


def main():
    if "--fit" in sys.argv:
        fit()
        return
    shape = colour.SpectralShape(380, 780, 5)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape)
    d65 = colour.SDS_ILLUMINANTS["D65"].copy().align(shape)

    def xyz_of(T):
        sd = colour.SpectralDistribution(dict(zip(WL, T)))
        return colour.sd_to_XYZ(sd, cmfs, d65, method="Integration") / 100

    white = xyz_of(np.ones_like(WL))
    white_xy = colour.XYZ_to_xy(white)
    out = []
    for stock, c, l_cm in CASES:
        T = 10 ** (-np.array(SPECTRA[stock]) * c * l_cm)
        xyz = xyz_of(T)
        lab = colour.XYZ_to_Lab(xyz, white_xy)
        srgb = np.clip(colour.XYZ_to_sRGB(xyz), 0, 1)
        out.append({
            "stock": stock, "conc_M": c, "path_cm": l_cm,
            "XYZ": [round(float(v), 6) for v in xyz],
            "Lab": [round(float(v), 4) for v in lab],
            "hex": "#" + "".join(f"{int(round(float(v) * 255)):02x}" for v in srgb),
        })
        print(stock, c, l_cm, out[-1]["hex"], np.round(lab, 2))
    pairs = []
    labs = [np.array(o["Lab"]) for o in out]
    for i in range(len(labs)):
        for j in range(i + 1, len(labs)):
            pairs.append({"a": labs[i].tolist(), "b": labs[j].tolist(),
                          "dE00": round(float(colour.delta_E(labs[i], labs[j], method="CIE 2000")), 5)})
    # small differences too (the tests' thresholds are 2 and 5)
    for d in ([1, 0, 0], [0, 2, 0], [0, 0, -3], [0.5, 1.5, 1]):
        a = labs[1]
        b = a + np.array(d, dtype=float)
        pairs.append({"a": a.tolist(), "b": b.tolist(), "dE00": round(float(colour.delta_E(a, b, method="CIE 2000")), 5)})
    doc = {
        "generator": f"scripts/golden/colour_reference.py (colour-science {colour.__version__})",
        "source": "aqueous KMnO4 and CuSO4 molar absorptivity measured by J. Chamberlain (CU Boulder) for PhET Beer's Law Lab",
        "method": "T = 10^(-eps c l); CIE 1931 2 deg tabulated CMFs, D65, 380-780/5 nm integration, Y(white)=1; CIELAB with that white",
        "white_XYZ": [round(float(v), 6) for v in white],
        "spectra": {k: v for k, v in SPECTRA.items()},
        "cases": out,
        "dE00_pairs": pairs,
    }
    path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "fixtures", "chem", "colour-reference.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
