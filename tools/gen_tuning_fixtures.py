"""Generate python-control reference fixtures for kendali's dead-time and tuning code.

Writes ``tests/fixtures/tuning.json`` (relative to the repository root):

* ``pade``   -- ``control.pade(T, n)`` for T in (0.1, 0.5, 1, 2.5) and n = 1..6:
  numerator and denominator coefficients in DESCENDING powers, normalised so the
  denominator is monic (python-control returns them with den[0] = 1 already).
* ``margin`` -- ``control.margin`` gain margin and phase-crossover frequency of a few
  rational plants and of FOPDT plants with the delay replaced by a 10th-order Padé
  approximant (the reference for Ku = gm, Tu = 2*pi/wcg).

How to run (from the repository root)::

    python tools/gen_tuning_fixtures.py

(``python`` from the environment of ``tools/README.md``: ``tools/requirements.txt``).
"""
import json
import math
import os

import control
import numpy as np
import scipy

out = {"meta": {"python_control": control.__version__, "numpy": np.__version__,
                "scipy": scipy.__version__,
                "conventions": "descending powers; denominators monic"}}

pade = []
for T in (0.1, 0.5, 1.0, 2.5):
    for n in range(1, 7):
        num, den = control.pade(T, n)
        num = np.asarray(num, float) / den[0]
        den = np.asarray(den, float) / den[0]
        pade.append({"delay": T, "order": n, "num": num.tolist(), "den": den.tolist()})
out["pade"] = pade

margin = []
plants = [("lag3", [1.0], [1.0, 3.0, 3.0, 1.0], 0.0),
          ("dc_motor_lag", [0.01], [0.005, 0.06, 0.1001, 0.0], 0.0),
          ("fopdt_1_1_1", [1.0], [1.0, 1.0], 1.0),
          ("fopdt_2_05_3", [2.0], [3.0, 1.0], 0.5)]
for name, num, den, L in plants:
    g = control.tf(num, den)
    if L > 0:
        pn, pd = control.pade(L, 10)
        g = g * control.tf(pn, pd)
    gm, pm, wcg, wcp = control.margin(g)
    margin.append({"name": name, "num": num, "den": den, "delay": L,
                   "gain_margin": float(gm), "phase_crossover": float(wcg)})
out["margin"] = margin

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
with open(os.path.join(REPO, "tests", "fixtures", "tuning.json"), "w") as f:
    json.dump(out, f, indent=1)
print("wrote tests/fixtures/tuning.json")
