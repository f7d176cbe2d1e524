#!/usr/bin/env python3
"""Regenerate tests/fixtures/chem/phreeqc-temperature.json: PHREEQC at temperatures other than 25 °C
(heat and temperature; docs/chemistry.md §6).

Needs:  pip install phreeqc==1.1.1        (IPhreeqc bindings with bundled databases)
Run by hand from the repo root:  python3 scripts/golden/phreeqc_temperature.py
Cases: the pH of pure water (minteq.v4.dat and phreeqc.dat, which has Kw's -analytic
expression, so it is a check on van 't Hoff's constant ΔH too), and the lead dissolved over
PbI2 from a Pb(NO3)2 + KI mixture (the golden-rain demonstration) with PbI2 an equilibrium phase.
Units: mol/L (density 1), °C.
"""
import json
import os

from phreeqc import Phreeqc


def run(db, text):
    ph = Phreeqc()
    ph.LoadBuiltInDatabase(db)
    ph.RunString(text)
    out = ph.GetSelectedOutput()
    return {k: v[-1] for k, v in out.items()}


water = []
for db in ("minteq.v4.dat", "phreeqc.dat"):
    for t in (10, 25, 37, 50, 70):
        r = run(db, f"SOLUTION 1\n temp {t}\n pH 7 charge\nSELECTED_OUTPUT\n -reset false\n -pH true\nEND\n")
        water.append({"db": db, "temperature_C": t, "pH": r["pH"]})

# 10 mL 0.02 M Pb(NO3)2 + 10 mL 0.04 M KI: 0.01 M Pb, 0.02 M I, K, 0.02 M NO3
pbi2 = []
for t in (25, 40, 60, 80, 95):
    r = run(
        "minteq.v4.dat",
        f"SOLUTION 1\n temp {t}\n units mol/l\n density 1\n pH 7 charge\n Pb 0.01\n I 0.02\n K 0.02\n N(5) 0.02\n"
        "EQUILIBRIUM_PHASES\n PbI2 0 0\nSELECTED_OUTPUT\n -reset false\n -totals Pb\n -equilibrium_phases PbI2\nEND\n",
    )
    pbi2.append({"temperature_C": t, "Pb_dissolved_M": r["Pb(mol/kgw)"], "PbI2_mol": r["PbI2"]})

out = {
    "source": "PHREEQC 3 (phreeqc==1.1.1), scripts/golden/phreeqc_temperature.py",
    "water": water,
    "pbi2": {"mix": [{"solution": "Pb(NO3)2", "conc_M": 0.02, "volume_mL": 10}, {"solution": "KI", "conc_M": 0.04, "volume_mL": 10}], "cases": pbi2},
}
path = os.path.join("tests", "fixtures", "chem", "phreeqc-temperature.json")
with open(path, "w") as f:
    json.dump(out, f, indent=1)
print(json.dumps(out, indent=1))
