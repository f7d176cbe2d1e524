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
minteq.v4.dat is run with the documented departures of src/chem/data/species.ts
(MINTEQ_OVERRIDES below: Fe(OH)2+ log K -5.67 as phreeqc.dat, wateq4f.dat and
llnl.dat, not minteq.v4's -4.594), so the goldens test the solver, not the choice.
Solids: SAT gives the precipitation onset of each solid for two stockroom solutions
mixed in equal volumes; EXCESS gives the saturation index of an amphoteric hydroxide
as more and more NaOH is added (it redissolves as plumbite, zincate, aluminate).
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
    "BaCl2": {"Ba": 1, "Cl": 2},
    "Na2SO4": {"Na": 2, "S(6)": 1},
    "H2SO4": {"S(6)": 1},
    "HNO3": {"N(5)": 1},
    "ZnSO4": {"Zn": 1, "S(6)": 1},
    "Al2(SO4)3": {"Al": 2, "S(6)": 3},
    "CaCl2": {"Ca": 1, "Cl": 2},
    "MgSO4": {"Mg": 1, "S(6)": 1},
    "NH4Cl": {"N(-3)": 1, "Cl": 1},
    "KBr": {"K": 1, "Br": 1},
    "limewater": {"Ca": 1},
    "water": {},
    "FeSO4": {"Fe(2)": 1, "S(6)": 3},  # in dilute H2SO4, as the stockroom keeps it
}

# Where src/chem/data/species.ts departs from minteq.v4.dat, with its reason there (Fe(OH)2+;
# the zinc ammines, which minteq.v4 lacks, from llnl.dat, written from NH4+ = NH3 + H+ -9.244); and
# the one solid of src/chem/data/solids.ts that minteq.v4.dat lacks (phreeqc.dat's).
MINTEQ_OVERRIDES = """SOLUTION_SPECIES
Fe+3 + 2H2O = Fe(OH)2+ + 2H+
    log_k -5.67
    -gamma 5.4 0
Zn+2 + NH4+ = ZnNH3+2 + H+
    log_k -7.1913
Zn+2 + 2NH4+ = Zn(NH3)2+2 + 2H+
    log_k -14.229
Zn+2 + 3NH4+ = Zn(NH3)3+2 + 3H+
    log_k -21.2667
Zn+2 + 4NH4+ = Zn(NH3)4+2 + 4H+
    log_k -28.6022
PHASES
Fe(OH)3(a)
    Fe(OH)3 + 3H+ = Fe+3 + 3H2O
    log_k 4.891
"""

# Our solids (src/chem/data/solids.ts) -> their minteq.v4.dat phase: the candidates of
# EQUILIBRIUM_PHASES, so PHREEQC chooses among exactly the solids the solver knows.
PHASE_OF = {
    "AgCl": "Cerargyrite", "AgI": "Iodyrite", "Ag2CO3": "Ag2CO3", "PbI2": "PbI2",
    "PbCl2": "Cotunnite", "PbSO4": "Anglesite", "PbCO3": "Cerussite", "Cu(OH)2": "Cu(OH)2",
    "Fe(OH)3": "Fe(OH)3(a)", "BaSO4": "Barite", "BaCO3": "Witherite", "Ag2O": "Ag2O",
    "Pb(OH)2": "PbO:0.3H2O", "Zn(OH)2": "Zn(OH)2(am)", "Al(OH)3": "Al(OH)3(am)",
    "Mg(OH)2": "Brucite", "AgBr": "Bromyrite", "CaCO3": "Calcite",
    "Cu2(OH)2CO3": "Malachite", "Ca(OH)2": "Portlandite", "CaSO4": "Gypsum",
    "Fe(OH)2": "Fe(OH)2",
}
PHASE_ELEMENTS = {
    "AgCl": "Ag Cl", "AgI": "Ag I", "Ag2CO3": "Ag C(4)", "PbI2": "Pb I", "PbCl2": "Pb Cl",
    "PbSO4": "Pb S(6)", "PbCO3": "Pb C(4)", "Cu(OH)2": "Cu(2)", "Fe(OH)3": "Fe(3)",
    "BaSO4": "Ba S(6)", "BaCO3": "Ba C(4)", "Ag2O": "Ag", "Pb(OH)2": "Pb", "Zn(OH)2": "Zn",
    "Al(OH)3": "Al", "Mg(OH)2": "Mg", "AgBr": "Ag Br", "CaCO3": "Ca C(4)",
    "Cu2(OH)2CO3": "Cu(2) C(4)", "Ca(OH)2": "Ca", "CaSO4": "Ca S(6)",
    "Fe(OH)2": "Fe(2)",
}


def totals(mix):
    v = sum(p["volume_mL"] for p in mix)
    out = {}
    for p in mix:
        for el, n in STOCK[p["solution"]].items():
            out[el] = out.get(el, 0.0) + n * p["conc_M"] * p["volume_mL"] / v
    return out


def candidates(mix):
    """Our solids whose elements are all in the mixture."""
    have = set(totals(mix))
    return [sol for sol, els in PHASE_ELEMENTS.items() if all(e in have for e in els.split())]


def equilibrate(mix):
    """PHREEQC (minteq.v4 + overrides) with every candidate solid allowed to precipitate."""
    cands = candidates(mix)
    ph = Phreeqc()
    ph.LoadBuiltInDatabase("minteq.v4.dat")
    lines = [MINTEQ_OVERRIDES, "SOLUTION 1", "  temp 25", "  units mol/l", "  density 1", "  pH 7 charge"]
    for el, c in totals(mix).items():
        lines.append(f"  {el} {c:.12g}")
    lines.append("EQUILIBRIUM_PHASES 1")
    for sol in cands:
        lines.append(f"  {PHASE_OF[sol]} 0 0")
    lines += ["SELECTED_OUTPUT", "  -reset false", "  -pH true", "  -equilibrium_phases " + " ".join(PHASE_OF[x] for x in cands)]
    ph.RunString("\n".join(lines) + "\nEND\n")
    if ph.GetErrorString():
        raise RuntimeError(ph.GetErrorString())
    out = {k: v[-1] for k, v in ph.GetSelectedOutput().items()}
    # mol of each solid per kg water (the last row is after the reaction); d_ = change
    return out["pH"], {sol: out[f"d_{PHASE_OF[sol]}"] for sol in cands}


def run(db, mix, phases=(), temp=25):
    ph = Phreeqc()
    ph.LoadBuiltInDatabase(db)
    lines = [MINTEQ_OVERRIDES] if db == "minteq.v4.dat" else []
    lines += ["SOLUTION 1", f"  temp {temp}", "  units mol/l", "  density 1", "  pH 7 charge"]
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
    # the new stockroom, copper, iron and aluminium salts and their mixtures with acids
    ("H2SO4 0.1 M", "phreeqc.dat", [m("H2SO4", 0.1, 50)]),
    ("H2SO4 0.01 M", "phreeqc.dat", [m("H2SO4", 0.01, 50)]),
    ("HNO3 0.1 M", "phreeqc.dat", [m("HNO3", 0.1, 50)]),
    ("HNO3 0.001 M", "phreeqc.dat", [m("HNO3", 0.001, 50)]),
    ("H2SO4 25 mL + NaOH 40 mL", "phreeqc.dat", [m("H2SO4", 0.1, 25), m("NaOH", 0.1, 40)]),
    ("NH4Cl 0.1 M", "phreeqc.dat", [m("NH4Cl", 0.1, 50)]),
    ("NH4Cl + NaOH 2:1 (ammonia buffer)", "phreeqc.dat", [m("NH4Cl", 0.1, 20), m("NaOH", 0.1, 10)]),
    ("KBr 0.1 M", "phreeqc.dat", [m("KBr", 0.1, 50)]),
    ("limewater 0.02 M", "phreeqc.dat", [m("limewater", 0.02, 50)]),
    ("limewater diluted 1:10", "phreeqc.dat", [m("limewater", 0.02, 5), m("water", 0, 45)]),
    ("limewater 25 mL + HCl 8 mL", "phreeqc.dat", [m("limewater", 0.02, 25), m("HCl", 0.1, 8)]),
    ("CaCl2 0.1 M", "minteq.v4.dat", [m("CaCl2", 0.1, 50)]),
    ("MgSO4 0.1 M", "minteq.v4.dat", [m("MgSO4", 0.1, 50)]),
    ("ZnSO4 0.1 M", "minteq.v4.dat", [m("ZnSO4", 0.1, 50)]),
    ("ZnSO4 0.01 M", "minteq.v4.dat", [m("ZnSO4", 0.01, 50)]),
    ("ZnSO4 0.1 M + HCl 0.1 M 1:1", "minteq.v4.dat", [m("ZnSO4", 0.1, 25), m("HCl", 0.1, 25)]),
    ("Al2(SO4)3 0.05 M", "minteq.v4.dat", [m("Al2(SO4)3", 0.05, 50)]),
    ("Al2(SO4)3 0.005 M", "minteq.v4.dat", [m("Al2(SO4)3", 0.005, 50)]),
    ("Al2(SO4)3 0.0005 M", "minteq.v4.dat", [m("Al2(SO4)3", 0.0005, 50)]),
    ("Al2(SO4)3 0.05 M + HCl 0.1 M 1:1", "minteq.v4.dat", [m("Al2(SO4)3", 0.05, 25), m("HCl", 0.1, 25)]),
    ("Al2(SO4)3 0.005 M + HCl 0.01 M 1:1", "minteq.v4.dat", [m("Al2(SO4)3", 0.005, 25), m("HCl", 0.01, 25)]),
    ("CuSO4 0.5 M", "minteq.v4.dat", [m("CuSO4", 0.5, 50)]),
    ("CuSO4 0.2 M", "minteq.v4.dat", [m("CuSO4", 0.2, 50)]),
    ("CuSO4 0.1 M", "minteq.v4.dat", [m("CuSO4", 0.1, 50)]),
    ("CuSO4 0.05 M", "minteq.v4.dat", [m("CuSO4", 0.05, 50)]),
    ("CuSO4 0.001 M", "minteq.v4.dat", [m("CuSO4", 0.001, 50)]),
    ("CuSO4 0.1 M + HCl 0.1 M 1:1", "minteq.v4.dat", [m("CuSO4", 0.1, 25), m("HCl", 0.1, 25)]),
    ("CuSO4 0.1 M + H2SO4 0.01 M 1:1", "minteq.v4.dat", [m("CuSO4", 0.1, 25), m("H2SO4", 0.01, 25)]),
    ("FeCl3 0.1 M", "minteq.v4.dat", [m("FeCl3", 0.1, 50)]),
    ("FeCl3 0.01 M", "minteq.v4.dat", [m("FeCl3", 0.01, 50)]),
    ("FeCl3 0.01 M + HCl 0.1 M 1:1", "minteq.v4.dat", [m("FeCl3", 0.01, 25), m("HCl", 0.1, 25)]),
    ("FeCl3 0.001 M + HNO3 0.01 M 1:1", "minteq.v4.dat", [m("FeCl3", 0.001, 25), m("HNO3", 0.01, 25)]),
    ("FeCl3 0.01 M + H2SO4 0.05 M 1:1", "minteq.v4.dat", [m("FeCl3", 0.01, 25), m("H2SO4", 0.05, 25)]),
    ("CuSO4 + FeCl3 + HCl", "minteq.v4.dat", [m("CuSO4", 0.1, 10), m("FeCl3", 0.01, 10), m("HCl", 0.01, 10)]),
    ("FeSO4 0.05 M (in H2SO4)", "minteq.v4.dat", [m("FeSO4", 0.05, 50)]),
    ("FeSO4 0.005 M (in H2SO4)", "minteq.v4.dat", [m("FeSO4", 0.005, 50)]),
    ("FeSO4 0.05 M + NaOH 0.2 M 1:1", "minteq.v4.dat", [m("FeSO4", 0.05, 25), m("NaOH", 0.2, 25)]),
]

# Saturation: equal volumes of the two salts, each at c (mol/L before mixing).
SAT = [
    ("AgCl", "Cerargyrite", "AgNO3", "NaCl", 1),
    ("PbI2", "PbI2", "Pb(NO3)2", "KI", 2),
    # the solids of the classic ion tests
    ("AgBr", "Bromyrite", "AgNO3", "KBr", 1),
    ("Ag2O", "Ag2O", "AgNO3", "NaOH", 1),
    ("Pb(OH)2", "PbO:0.3H2O", "Pb(NO3)2", "NaOH", 2),
    ("Zn(OH)2", "Zn(OH)2(am)", "ZnSO4", "NaOH", 2),
    ("Al(OH)3", "Al(OH)3(am)", "Al2(SO4)3", "NaOH", 4),
    ("Mg(OH)2", "Brucite", "MgSO4", "NaOH", 2),
    ("Ca(OH)2", "Portlandite", "CaCl2", "NaOH", 2),
    ("CaCO3", "Calcite", "CaCl2", "Na2CO3", 1),
    ("CaCO3", "Calcite", "limewater", "Na2CO3", 1),
    ("CaSO4", "Gypsum", "CaCl2", "Na2SO4", 1),
    ("Cu2(OH)2CO3", "Malachite", "CuSO4", "Na2CO3", 1),
    ("Fe(OH)2", "Fe(OH)2", "FeSO4", "NaOH", 6),
]

# Mixtures at stockroom strength with every candidate solid allowed (EQUILIBRIUM_PHASES):
# which solids form, how much, and the pH after (the classic ion tests). No
# nitrate with ammonia here: in a reaction step PHREEQC lets N(5) and N(-3) react (to
# nitrite, acid), a redox equilibrium that is no part of the solver or of the beaker.
EQUIL_CASES = [
    ("AgNO3 + NaOH: brown Ag2O", [m("AgNO3", 0.1, 5), m("NaOH", 0.1, 5)]),
    ("AgNO3 + KBr: cream AgBr", [m("AgNO3", 0.1, 5), m("KBr", 0.1, 5)]),
    ("Pb(NO3)2 + NaOH: white Pb(OH)2", [m("Pb(NO3)2", 0.1, 5), m("NaOH", 0.1, 10)]),
    ("Pb(NO3)2 + excess NaOH: plumbite", [m("Pb(NO3)2", 0.1, 1), m("NaOH", 1, 10)]),
    ("ZnSO4 + NaOH: white Zn(OH)2", [m("ZnSO4", 0.1, 5), m("NaOH", 0.1, 5)]),
    ("ZnSO4 + excess NaOH: zincate", [m("ZnSO4", 0.1, 1), m("NaOH", 2, 10)]),
    ("ZnSO4 + excess NH3: zinc ammine", [m("ZnSO4", 0.1, 1), m("NH3", 2, 10)]),
    ("Al2(SO4)3 + NaOH: white Al(OH)3", [m("Al2(SO4)3", 0.05, 5), m("NaOH", 0.1, 5)]),
    ("Al2(SO4)3 + excess NaOH: aluminate", [m("Al2(SO4)3", 0.05, 1), m("NaOH", 2, 10)]),
    ("Al2(SO4)3 + excess NH3: the amorphous phase dissolves too", [m("Al2(SO4)3", 0.05, 1), m("NH3", 2, 10)]),
    ("MgSO4 + NaOH: white Mg(OH)2", [m("MgSO4", 0.1, 5), m("NaOH", 0.1, 5)]),
    ("MgSO4 + NH3", [m("MgSO4", 0.1, 5), m("NH3", 1, 5)]),
    ("CaCl2 + NaOH 1 M: Ca(OH)2", [m("CaCl2", 0.1, 5), m("NaOH", 1, 5)]),
    ("CaCl2 + H2SO4: gypsum", [m("CaCl2", 0.2, 5), m("H2SO4", 0.2, 5)]),
    ("limewater + Na2CO3: milky CaCO3", [m("limewater", 0.02, 10), m("Na2CO3", 0.1, 1)]),
    ("CuSO4 + Na2CO3: basic copper carbonate", [m("CuSO4", 0.1, 5), m("Na2CO3", 0.1, 5)]),
    ("CuSO4 + NaOH: Cu(OH)2", [m("CuSO4", 0.1, 5), m("NaOH", 0.1, 10)]),
    ("FeCl3 + NaOH: Fe(OH)3", [m("FeCl3", 0.1, 5), m("NaOH", 0.1, 10)]),
    ("BaCl2 + H2SO4: BaSO4", [m("BaCl2", 0.1, 5), m("H2SO4", 0.1, 5)]),
]

# Activity coefficients at other temperatures (PHREEQC's DH_A, DH_B follow the dielectric
# constant of water): strong acid, where the pH is -log(gamma m) and nothing else.
PH_T_CASES = [
    ("HCl 0.1 M", [m("HCl", 0.1, 50)]),
    ("HCl 0.01 M", [m("HCl", 0.01, 50)]),
    ("HCl 0.1 M + NaCl 0.4 M", [m("HCl", 0.2, 25), m("NaCl", 0.8, 25)]),
]
TEMPS = [0, 25, 50, 90]

# Amphoteric hydroxides: metal salt (conc_M, 10 mL) + NaOH 10 mL at each conc; SI of the phase.
EXCESS = [
    ("Pb(OH)2", "PbO:0.3H2O", "Pb(NO3)2", 0.01, [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]),
    ("Zn(OH)2", "Zn(OH)2(am)", "ZnSO4", 0.01, [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]),
    ("Al(OH)3", "Al(OH)3(am)", "Al2(SO4)3", 0.005, [0.01, 0.02, 0.05, 0.1, 0.2, 0.5]),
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
    for s in sat:
        mix_at = lambda f: [m(s["a"], f * s["onset_c_M"], 10), m(s["b"], f * s["ratio"] * s["onset_c_M"], 10)]
        s["forms_above_onset"] = equilibrate(mix_at(1.1))[1][s["solid"]] > 0
        s["forms_below_onset"] = equilibrate(mix_at(0.9))[1][s["solid"]] > 0
    equil = []
    for name, mix in EQUIL_CASES:
        pH, mol = equilibrate(mix)
        equil.append({"name": name, "mix": mix, "pH": round(pH, 4), "solids_mol_per_kgw": mol})
    ph_t = []
    for name, mix in PH_T_CASES:
        for t in TEMPS:
            ph_t.append({"name": name, "mix": mix, "temperature_C": t, "pH_minteq_v4": round(run("minteq.v4.dat", mix, temp=t)["pH"], 4)})
    excess = []
    for solid, phase, salt, c, naoh in EXCESS:
        db = "minteq.v4.dat"
        points = []
        for n in naoh:
            r = run(db, [m(salt, c, 10), m("NaOH", n, 10)], phases=(phase,))
            points.append({"naoh_M": n, "si": round(r[f"si_{phase}"], 4), "pH": round(r["pH"], 4)})
        excess.append({"solid": solid, "phase": phase, "database": db, "salt": salt, "conc_M": c, "volume_mL_each": 10, "points": points})
    out = {
        "generator": "scripts/golden/phreeqc_golden.py (PyPI phreeqc 1.1.1, IPhreeqc 3.x)",
        "minteq_v4_overrides": MINTEQ_OVERRIDES,
        "units": "conc_M mol/L before mixing, volume_mL mL; pH = -log10 a(H+); si = log10 IAP/K",
        "ph": ph_cases,
        "saturation": sat,
        "excess": excess,
        "equilibrium": equil,
        "ph_temperature": ph_t,
    }
    path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "fixtures", "chem", "phreeqc-ph.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    for c in ph_cases:
        print(f'{c["name"]:40s} {c["pH_minteq_v4"]:.3f} {c.get("pH_phreeqc_dat", "")}')
    for s in sat:
        print(s["solid"], "onset", s["onset_c_M"], s["forms_above_onset"], s["forms_below_onset"])
    for e in equil:
        print(f'{e["name"]:40s} {e["pH"]:.3f}', {k: v for k, v in e["solids_mol_per_kgw"].items() if v > 0})


if __name__ == "__main__":
    main()
