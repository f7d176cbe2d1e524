#!/usr/bin/env python3
"""Regenerate tests/fixtures/chem/phreeqc-ph.json: pH and saturation indices from PHREEQC.

Needs:  pip install phreeqc==1.1.1        (IPhreeqc bindings with bundled databases)
Run by hand from the repo root:  python3 scripts/golden/phreeqc_golden.py
The tests read the JSON only; they never need Python.

Each case is a mixture of stockroom solutions (ids as in src/chem/data/stockroom.ts,
conc_M in mol/L, volume_mL in mL). This script turns the mixture into PHREEQC element
totals (mol/L, density 1) with pH fixed by charge balance, i.e. exactly the proton
condition the TypeScript solver uses, and records PHREEQC's pH (-log a_H+) and SI.
Each pH case is run with minteq.v4.dat (the database most of our constants come
from) and, where it has the elements (no Ag, I or acetate), with phreeqc.dat too.
"""
import json
import os

from phreeqc import Phreeqc

# stock id -> PHREEQC element totals per mol of formula unit (redox elements by
# valence, e.g. Cu(2), Fe(3), so PHREEQC keeps them as given; neutral salts: the
# proton balance comes from the charge balance on pH)
STOCK = {
    "HCl": {"Cl": 1},
    "NaOH": {"Na": 1},
    "CH3COOH": {"Acetate": 1},
    "NH3": {"N(-3)": 1},
    "NaCl": {"Na": 1, "Cl": 1},
    "AgNO3": {"Ag": 1, "N(5)": 1},
    "Pb(NO3)2": {"Pb": 1, "N(5)": 2},
    "KI": {"K": 1, "I": 1},
    "Na2CO3": {"Na": 2, "C(4)": 1},
    "CuSO4": {"Cu(2)": 1, "S(6)": 1},
    "FeCl3": {"Fe(3)": 1, "Cl": 3},
}


def totals(mix):
    v = sum(p["volume_mL"] for p in mix)
    out = {}
    for p in mix:
        for el, n in STOCK[p["solution"]].items():
            out[el] = out.get(el, 0.0) + n * p["conc_M"] * p["volume_mL"] / v
    return out


def run(db, mix, phases=()):
    ph = Phreeqc()
    ph.LoadBuiltInDatabase(db)
    lines = ["SOLUTION 1", "  temp 25", "  units mol/l", "  density 1", "  pH 7 charge"]
    for el, c in totals(mix).items():
        lines.append(f"  {el} {c:.12g}")
    sel = ["SELECTED_OUTPUT", "  -reset false", "  -pH true", "  -ionic_strength true"]
    if phases:
        sel.append("  -saturation_indices " + " ".join(phases))
    ph.RunString("\n".join(lines + sel) + "\nEND\n")
    out = ph.GetSelectedOutput()
    return {k: v[-1] for k, v in out.items()}


def m(solution, conc_M, volume_mL):
    return {"solution": solution, "conc_M": conc_M, "volume_mL": volume_mL}


PH_CASES = [
    ("pure water", "phreeqc.dat", []),
    ("HCl 0.1 M", "phreeqc.dat", [m("HCl", 0.1, 50)]),
    ("HCl 0.01 M", "phreeqc.dat", [m("HCl", 0.01, 50)]),
    ("HCl 1e-5 M", "phreeqc.dat", [m("HCl", 1e-5, 50)]),
    ("HCl 1e-7 M (near neutral)", "phreeqc.dat", [m("HCl", 1e-7, 50)]),
    ("NaOH 0.1 M", "phreeqc.dat", [m("NaOH", 0.1, 50)]),
    ("NaOH 0.001 M", "phreeqc.dat", [m("NaOH", 0.001, 50)]),
    ("NH3 0.1 M", "phreeqc.dat", [m("NH3", 0.1, 50)]),
    ("NH3 0.01 M", "phreeqc.dat", [m("NH3", 0.01, 50)]),
    ("NH3/NH4Cl buffer 2:1", "phreeqc.dat", [m("NH3", 0.1, 20), m("HCl", 0.1, 10)]),
    ("NH4Cl (NH3 + HCl 1:1)", "phreeqc.dat", [m("NH3", 0.1, 20), m("HCl", 0.1, 20)]),
    ("Na2CO3 0.1 M", "phreeqc.dat", [m("Na2CO3", 0.1, 50)]),
    ("Na2CO3 0.01 M", "phreeqc.dat", [m("Na2CO3", 0.01, 50)]),
    ("NaHCO3 (Na2CO3 + HCl 1:1)", "phreeqc.dat", [m("Na2CO3", 0.1, 20), m("HCl", 0.1, 20)]),
    ("CO2(aq) (Na2CO3 + HCl 1:2)", "phreeqc.dat", [m("Na2CO3", 0.01, 20), m("HCl", 0.01, 40)]),
    ("HCl 25 mL + NaOH 20 mL", "phreeqc.dat", [m("HCl", 0.1, 25), m("NaOH", 0.1, 20)]),
    ("HCl 25 mL + NaOH 24.9 mL", "phreeqc.dat", [m("HCl", 0.1, 25), m("NaOH", 0.1, 24.9)]),
    ("HCl 25 mL + NaOH 25.1 mL", "phreeqc.dat", [m("HCl", 0.1, 25), m("NaOH", 0.1, 25.1)]),
    ("acetic acid 0.1 M", "minteq.v4.dat", [m("CH3COOH", 0.1, 50)]),
    ("acetic acid 0.001 M", "minteq.v4.dat", [m("CH3COOH", 0.001, 50)]),
    ("acetate buffer (half neutralised)", "minteq.v4.dat", [m("CH3COOH", 0.1, 20), m("NaOH", 0.1, 10)]),
    ("acetic acid + NaOH 20 of 25 mL", "minteq.v4.dat", [m("CH3COOH", 0.1, 25), m("NaOH", 0.1, 20)]),
    ("sodium acetate (equivalence)", "minteq.v4.dat", [m("CH3COOH", 0.1, 25), m("NaOH", 0.1, 25)]),
    ("CuSO4 0.01 M (hydrolysis)", "minteq.v4.dat", [m("CuSO4", 0.01, 50)]),
    ("FeCl3 0.001 M (hydrolysis)", "minteq.v4.dat", [m("FeCl3", 0.001, 50)]),
]

# Saturation: equal volumes of the two salts, each at c (mol/L before mixing).
SAT = [
    ("AgCl", "Cerargyrite", "AgNO3", "NaCl", 1),
    ("PbI2", "PbI2", "Pb(NO3)2", "KI", 2),
]


def si(db, phase, a, b, ratio, c):
    r = run(db, [m(a, c, 10), m(b, ratio * c, 10)], phases=(phase,))
    return r[f"si_{phase}"]


def onset(db, phase, a, b, ratio):
    lo, hi = 1e-8, 1.0
    for _ in range(80):
        mid = (lo * hi) ** 0.5
        if si(db, phase, a, b, ratio, mid) > 0:
            hi = mid
        else:
            lo = mid
    return (lo * hi) ** 0.5


def main():
    ph_cases = []
    for name, db, mix in PH_CASES:
        r = run("minteq.v4.dat", mix)
        case = {"name": name, "mix": mix, "pH_minteq_v4": round(r["pH"], 4), "ionic_strength": r["mu"]}
        if db == "phreeqc.dat":
            case["pH_phreeqc_dat"] = round(run(db, mix)["pH"], 4)
        ph_cases.append(case)
    sat = []
    for solid, phase, a, b, ratio in SAT:
        db = "minteq.v4.dat"
        points = []
        for c in (1e-6, 1e-5, 3e-5, 1e-4, 1e-3, 1e-2):
            points.append({"c_M": c, "si": round(si(db, phase, a, b, ratio, c), 4)})
        sat.append({
            "solid": solid, "phase": phase, "database": db, "a": a, "b": b, "ratio": ratio,
            "volume_mL_each": 10, "onset_c_M": onset(db, phase, a, b, ratio), "points": points,
        })
    out = {
        "generator": "scripts/golden/phreeqc_golden.py (PyPI phreeqc 1.1.1, IPhreeqc 3.x)",
        "units": "conc_M mol/L before mixing, volume_mL mL; pH = -log10 a(H+); si = log10 IAP/K",
        "ph": ph_cases,
        "saturation": sat,
    }
    path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "fixtures", "chem", "phreeqc-ph.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    for c in ph_cases:
        print(f'{c["name"]:40s} {c["pH_minteq_v4"]:.3f} {c.get("pH_phreeqc_dat", "")}')
    for s in sat:
        print(s["solid"], "onset", s["onset_c_M"])


if __name__ == "__main__":
    main()
