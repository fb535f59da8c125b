"""Generate scipy / python-control reference fixtures for kendali's discretisation (issue 11).

What it generates
-----------------
``tests/fixtures/discretize.json`` (path relative to the repository root), containing:

* ``meta`` -- library versions and conventions.
* ``siso`` -- transfer functions (an integrator, a double pole at the origin's neighbour, a
  lightly damped pair, systems with minimum- and non-minimum-phase zeros, a biproper one).
  Each record holds ``num``/``den`` (descending powers), the sample time ``ts``, the
  controllable canonical realisation ``A, B, C, D`` (``scipy.signal.tf2ss``, which is the
  same realisation as kendali's ``StateSpace::from_transfer_function``), and under
  ``methods`` one entry per method with the discretised matrices (``scipy.signal
  .cont2discrete`` on ``(A, B, C, D)``) and transfer function (``cont2discrete`` on
  ``(num, den)``, i.e. scipy's own tf2ss -> discretise -> ss2tf).  ``matched`` comes from
  ``control.sample_system(tf, ts, 'matched')`` (python-control 0.10.2; transfer function
  only) and ``tustin_prewarp`` from ``control.sample_system(..., 'tustin',
  prewarp_frequency=w)``.  A method that the reference rejects (``impulse`` with D != 0) or
  that gives NaN (python-control's ``matched`` with a pole at s = 0) is ``null``.
* ``mimo`` -- state-space models with the same per-method matrices.

Methods: zoh, foh, impulse, euler (alpha 0), backward_diff (alpha 1), bilinear
(alpha 1/2), gbt with alpha 0.3 and 0.8.

Conventions: polynomial coefficients in DESCENDING powers, denominators monic; matrices as
lists of rows; floats written with full (round-trip) precision.

How to run (from the repository root)
-------------------------------------
    python tools/gen_discretize_fixtures.py

The output is deterministic (no randomness).
"""

import json
import os
import platform
import warnings

import numpy as np
import scipy
from scipy import signal

import control as ct

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "tests", "fixtures", "discretize.json")

METHODS = [
    ("zoh", "zoh", None),
    ("foh", "foh", None),
    ("impulse", "impulse", None),
    ("euler", "euler", None),
    ("backward_diff", "backward_diff", None),
    ("bilinear", "bilinear", None),
    ("gbt_0.3", "gbt", 0.3),
    ("gbt_0.8", "gbt", 0.8),
]

SISO = [
    # name, num, den, ts, prewarp frequency
    ("first_order", [1.0], [1.0, 1.0], 0.1, 2.0),
    ("integrator", [1.0], [1.0, 0.0], 0.5, 1.0),
    ("integrator_lag", [2.0], [1.0, 2.0, 0.0], 0.1, 1.0),
    ("lightly_damped", [9.0], [1.0, 0.3, 9.0], 0.05, 3.0),
    ("with_zero", [4.0, 2.0], [1.0, 7.0, 14.0, 8.0], 0.2, 1.0),
    ("nonminimum_phase", [-1.0, 2.0], [1.0, 2.0, 2.0], 0.1, 1.5),
    ("biproper", [2.0, 3.0, 1.0], [1.0, 2.0, 5.0], 0.1, 2.0),
    ("unstable", [1.0, 1.0], [1.0, 2.5, -1.5], 0.05, 1.0),
]

MIMO = [
    (
        "mimo_3x2x2",
        [[-1.0, 2.0, 0.0], [-2.0, -1.0, 0.5], [0.0, 0.3, -3.0]],
        [[1.0, 0.0], [0.0, 2.0], [0.5, -1.0]],
        [[1.0, 0.0, 1.0], [0.0, 1.0, -0.5]],
        [[0.0, 0.0], [0.0, 0.0]],
        0.1,
    ),
    (
        "mimo_feedthrough",
        [[-0.5, 1.0], [-1.0, -0.5]],
        [[1.0, 0.0], [0.0, 1.0]],
        [[1.0, 1.0], [0.0, 2.0]],
        [[0.1, 0.0], [0.0, -0.2]],
        0.2,
    ),
    (
        "double_integrator",
        [[0.0, 1.0], [0.0, 0.0]],
        [[0.0, 1.0], [1.0, 0.0]],
        [[1.0, 0.0], [0.0, 1.0]],
        [[0.0, 0.0], [0.0, 0.0]],
        0.1,
    ),
]


def mat(m):
    return [[float(v) for v in row] for row in np.atleast_2d(np.asarray(m, dtype=float))]


def poly(p):
    return [float(v) for v in np.atleast_1d(np.asarray(p, dtype=float)).ravel()]


def ss_methods(a, b, c, d, ts):
    out = {}
    for key, method, alpha in METHODS:
        try:
            ad, bd, cd, dd, _ = signal.cont2discrete((a, b, c, d), ts, method=method, alpha=alpha)
        except ValueError:
            out[key] = None
            continue
        out[key] = {"A": mat(ad), "B": mat(bd), "C": mat(cd), "D": mat(dd)}
    return out


def monic(num, den):
    num = np.atleast_1d(np.asarray(num, dtype=float)).ravel()
    den = np.atleast_1d(np.asarray(den, dtype=float)).ravel()
    return poly(num / den[0]), poly(den / den[0])


def siso_record(name, num, den, ts, w):
    a, b, c, d = signal.tf2ss(num, den)
    methods = ss_methods(a, b, c, d, ts)
    for key, method, alpha in METHODS:
        if methods[key] is None:
            continue
        n_d, d_d, _ = signal.cont2discrete((num, den), ts, method=method, alpha=alpha)
        methods[key]["num"], methods[key]["den"] = monic(n_d[0], d_d)
    g = ct.tf(num, den)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gm = ct.sample_system(g, ts, method="matched")
    mn, md = monic(gm.num[0][0], gm.den[0][0])
    methods["matched"] = None if not np.all(np.isfinite(mn + md)) else {"num": mn, "den": md}
    gp = ct.sample_system(g, ts, method="tustin", prewarp_frequency=w)
    pn, pd = monic(gp.num[0][0], gp.den[0][0])
    methods["tustin_prewarp"] = {"prewarp": w, "num": pn, "den": pd}
    return {
        "name": name,
        "num": poly(num),
        "den": poly(den),
        "ts": ts,
        "A": mat(a),
        "B": mat(b),
        "C": mat(c),
        "D": mat(d),
        "methods": methods,
    }


def main():
    siso = [siso_record(*r) for r in SISO]
    mimo = []
    for name, a, b, c, d, ts in MIMO:
        a, b, c, d = (np.array(x, dtype=float) for x in (a, b, c, d))
        mimo.append(
            {
                "name": name,
                "ts": ts,
                "A": mat(a),
                "B": mat(b),
                "C": mat(c),
                "D": mat(d),
                "methods": ss_methods(a, b, c, d, ts),
            }
        )
    meta = {
        "generator": "tools/gen_discretize_fixtures.py",
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "python-control": ct.__version__,
        "python": platform.python_version(),
        "methods": {k: (m if a is None else f"{m} alpha={a}") for k, m, a in METHODS},
        "notes": "matrices from scipy.signal.cont2discrete on (A, B, C, D); num/den from "
        "cont2discrete on (num, den); matched and tustin_prewarp from control.sample_system; "
        "null = rejected by the reference (impulse with D != 0) or NaN (matched with a pole "
        "at s = 0).",
    }
    with open(OUT, "w") as fh:
        json.dump({"meta": meta, "siso": siso, "mimo": mimo}, fh, indent=1)
        fh.write("\n")
    print(f"wrote {OUT}: {len(siso)} SISO, {len(mimo)} MIMO")


if __name__ == "__main__":
    main()
