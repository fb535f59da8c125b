"""Generate python-control reference fixtures for kendali's frequency analysis.

What it generates
-----------------
``tests/fixtures/frequency.json`` (path relative to the repository root): a list of seeded
random loop transfer functions L(s) (and a few discrete ones, L(z) with sample time dt) with

* ``num``, ``den``  -- coefficients in DESCENDING powers, den monic;
* ``dt``            -- null for continuous time, the sample time otherwise;
* ``margin``        -- ``control.stability_margins(L)``: gm (a RATIO, not dB -- python-control
  issue #947), pm (degrees), sm (min |1 + L| over local minima at w > 0), wpc, wgc, wms;
* ``all``           -- ``stability_margins(L, returnall=True)``: every crossing found;
* ``closed_loop_bandwidth`` -- ``control.bandwidth(feedback(L, 1))`` (exactly -3 dB, refined
  by brentq after a grid bracket; nan for an infinite DC gain);
* ``bode``          -- magnitude (absolute) and phase (degrees, from numpy.angle, i.e. wrapped
  to (-180, 180]) at the fixed frequencies ``omega``.

python-control's continuous-time margins are computed by polynomial root finding
(``_poly_iw_*``: roots of |N(jw)|^2 - |D(jw)|^2 and of Im(N(jw) conj D(jw))), so they are
refined values; the discrete ones use the polynomial-in-z method unless python-control warns
of numerical inaccuracy (we record ``method`` in each record: "poly" or "frd"; frd values are
only grid-accurate).

Systems: ``control.rss(n, 1, 1)`` with ``np.random.seed(seed)`` immediately before each call,
orders cycling 1..6; the loop gain is scaled so that |L(j w0)| = 2 at w0 = 1 rad/s (so
crossings exist); every third system gets an integrator (L/s); every fifth is discretised with
``control.c2d(L, 0.05, 'zoh')``. Non-finite floats are written as the strings "inf", "-inf",
"nan".

How to run (from the repository root)
-------------------------------------
    python tools/gen_freq_fixtures.py

(``python`` from the environment of ``tools/README.md``: ``tools/requirements.txt``).
"""
import json
import os
import warnings

import numpy as np
import control


def f(x):
    x = float(x)
    if np.isnan(x):
        return "nan"
    if np.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def arr(a):
    return [f(v) for v in np.atleast_1d(np.asarray(a, dtype=float))]


def record(name, L):
    num = np.asarray(L.num[0][0], dtype=float)
    den = np.asarray(L.den[0][0], dtype=float)
    num, den = num / den[0], den / den[0]
    L = control.tf(num, den, L.dt) if L.isdtime() else control.tf(num, den)
    method = "poly"
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        gm, pm, sm, wpc, wgc, wms = control.stability_margins(L)
        if any("frd" in str(x.message) for x in w):
            method = "frd"
    GM, PM, SM, W180, WC, WS = control.stability_margins(L, returnall=True)
    if L.isdtime():
        omega = np.logspace(-2, np.log10(np.pi / L.dt) - 0.01, 40)
    else:
        omega = np.logspace(-2, 2, 40)
    resp = np.array([complex(L(1j * w)) if not L.isdtime() else complex(L(np.exp(1j * w * L.dt)))
                     for w in omega])
    # Closed-loop T = L/(1 + L): python-control's bandwidth (first -3 dB point, brentq-refined).
    T = control.feedback(L, 1)
    try:
        bw = control.bandwidth(T)
    except Exception:
        bw = float("nan")
    return {
        "name": name,
        "closed_loop_bandwidth": f(bw),
        "num": arr(num),
        "den": arr(den),
        "dt": None if not L.isdtime() else float(L.dt),
        "method": method,
        "margin": {"gm": f(gm), "pm": f(pm), "sm": f(sm), "wpc": f(wpc), "wgc": f(wgc), "wms": f(wms)},
        "all": {"gm": arr(GM), "pm": arr(PM), "sm": arr(SM), "wpc": arr(W180), "wgc": arr(WC),
                "wms": arr(WS)},
        "bode": {"omega": arr(omega), "mag": arr(np.abs(resp)), "phase_deg": arr(np.angle(resp, deg=True))},
    }


def main():
    out = []
    for seed in range(60):
        n = 1 + seed % 6
        np.random.seed(seed)
        G = control.ss2tf(control.rss(n, 1, 1, strictly_proper=True))
        if seed % 3 == 0:
            G = G * control.tf([1.0], [1.0, 0.0])
        g1 = abs(complex(G(1j)))
        if g1 == 0 or not np.isfinite(g1):
            continue
        L = G * (2.0 / g1)
        if seed % 5 == 4:
            L = control.c2d(control.ss(L), 0.05, "zoh")
            L = control.ss2tf(L)
        out.append(record(f"rss_seed{seed}", L))
    meta = {
        "generator": "tools/gen_freq_fixtures.py",
        "control": control.__version__,
        "numpy": np.__version__,
        "conventions": "descending coefficients, den monic; gm as ratio; pm, phase in degrees",
    }
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with open(os.path.join(repo, "tests", "fixtures", "frequency.json"), "w") as fh:
        json.dump({"meta": meta, "systems": out}, fh, indent=1)
    print(len(out), "systems")


if __name__ == "__main__":
    main()
