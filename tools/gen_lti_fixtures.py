"""Generate python-control reference fixtures for kendali's LTI foundation.

What it generates
-----------------
``tests/fixtures/lti.json`` (path relative to the repository root), containing:

* ``meta``  -- library versions, conventions, and notes on how values were produced.
* ``siso``  -- 48 seeded random stable SISO systems (``control.rss(n, 1, 1)``, orders
  cycling 1..8; every third one with ``strictly_proper=False`` and D != 0) plus the
  named plants dc_motor, avr_ka10_closed, beam, pendulum_alpha, pendulum_theta and
  quad_xz.  Each record holds the state-space matrices (null for TF-only plants),
  the transfer function (from ``control.ss2tf`` or as given), poles, zeros, DC gain,
  a time grid with step and impulse responses, ``control.step_info``, a sample time
  and the ZOH / Tustin discretisations (``control.c2d``), and a frequency response.
* ``mimo``  -- 10 seeded random stable 2x2 systems (``control.rss(n, 2, 2)``, orders
  cycling 2..6) with matrices, poles, DC gain, per-channel transfer functions,
  ZOH / Tustin discretisations and step responses.

Conventions: polynomial coefficients in DESCENDING powers; transfer-function
denominators normalised monic (num and den divided by den[0]); complex numbers as
[re, im]; root lists sorted by (re, im) ascending; matrices as lists of rows; floats
written with full (round-trip) precision; non-finite floats as the strings "inf",
"-inf", "nan".

Default time grid: ``control.timeresp._ideal_tfinal_and_dt(sys, is_step=True)``
(private helper of python-control 0.10.2, returns ``(tfinal, dt)``); random systems
use ``t = np.linspace(0, tfinal, N)``.

How to run (from the repository root)
-------------------------------------
    python tools/gen_lti_fixtures.py

(``python`` from the environment of ``tools/README.md``: ``tools/requirements.txt``).
The output is deterministic: all randomness comes from ``np.random.seed(seed)``
immediately before each ``control.rss`` call.

Versions used to produce the committed fixture
----------------------------------------------
python-control 0.10.2, scipy 1.17.1, numpy 2.4.6, sympy 1.14.0 (the exact versions
are also recorded in the fixture's "meta" object).
"""

import json
import math
import os
import platform
import sys
import warnings

import numpy as np
import scipy
import sympy as sp

import control as ct
from control.timeresp import _ideal_tfinal_and_dt

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "tests", "fixtures", "lti.json")

N_RANDOM_SISO = 48          # orders cycle 1..8 -> 6 systems per order
N_RANDOM_MIMO = 10          # orders cycle 2..6
N_T_RANDOM_SISO = 501       # time samples for random SISO (501 keeps the file small)
N_T_MIMO = 501
MAX_REAL_POLE = -1e-3       # strict stability requirement
MAX_POLE_RATIO = 1e4        # max|p| / min|p| conditioning limit
NUM_LEADING_RTOL = 1e-10    # |num[0]| / max|num| below this = round-off leading term
OMEGA = np.logspace(-2, 2, 10)
STEP_INFO_KEYS = ["RiseTime", "SettlingTime", "SettlingMin", "SettlingMax",
                  "Overshoot", "Undershoot", "Peak", "PeakTime", "SteadyStateValue"]


# ---------------------------------------------------------------------------
# Serialisation helpers
# ---------------------------------------------------------------------------

def fnum(x):
    """Python float, or "inf"/"-inf"/"nan" for non-finite values."""
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def sanitize(obj):
    """Recursively convert numpy scalars/arrays to JSON-ready Python objects."""
    if isinstance(obj, dict):
        return {k: sanitize(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [sanitize(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return sanitize(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return fnum(obj)
    if isinstance(obj, (complex, np.complexfloating)):
        raise TypeError("complex value must be converted to [re, im] explicitly")
    return obj


def mat(M):
    return [[float(v) for v in row] for row in np.atleast_2d(np.asarray(M, dtype=float))]


def vec(v):
    return [float(x) for x in np.asarray(v, dtype=float).ravel()]


def roots_list(r):
    r = np.atleast_1d(np.asarray(r, dtype=complex))
    return [[float(z.real), float(z.imag)]
            for z in sorted(r, key=lambda z: (z.real, z.imag))]


def monic(num, den):
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    return num / den[0], den / den[0]


def tf_coeffs(tf):
    """(num, den) of a SISO TransferFunction, normalised monic."""
    return monic(tf.num_array[0][0], tf.den_array[0][0])


def sig3(x):
    return float("%.3g" % x)


def sample_time(poles):
    mags = np.abs(np.asarray(poles, dtype=complex))
    mags = mags[mags > 0]
    if mags.size == 0:
        return None
    return sig3(0.1 * np.min(1.0 / mags))


def default_grid(sys_):
    try:
        tfinal, dt = _ideal_tfinal_and_dt(sys_)
        return float(tfinal), float(dt)
    except Exception:  # pragma: no cover - helper missing / signature changed
        return None, None


def capture(record, fn, *args, **kwargs):
    """Call fn, collecting warning messages into record["warnings"]."""
    with warnings.catch_warnings(record=True) as wl:
        warnings.simplefilter("always")
        out = fn(*args, **kwargs)
    for w in wl:
        msg = "%s: %s" % (w.category.__name__, str(w.message).strip())
        if msg not in record.setdefault("warnings", []):
            record["warnings"].append(msg)
    return out


def do_step_info(record, sys_, t):
    try:
        info = capture(record, ct.step_info, sys_, T=t)
        record["step_info"] = {k: float(info[k]) for k in STEP_INFO_KEYS}
        bad = [k for k in STEP_INFO_KEYS if not math.isfinite(info[k])]
        if bad:
            record["step_info_note"] = "non-finite fields: " + ", ".join(bad)
    except Exception as e:  # record python-control's failure verbatim
        record["step_info"] = None
        record["step_info_error"] = "%s: %s" % (type(e).__name__, e)


# ---------------------------------------------------------------------------
# SISO records
# ---------------------------------------------------------------------------

def siso_record(name, ss, tf, t, extra=None):
    """Build a SISO record.  ss may be None (TF-only plant)."""
    rec = {"name": name}
    if extra:
        rec.update(extra)
    if ss is not None:
        rec.update(A=mat(ss.A), B=mat(ss.B), C=mat(ss.C), D=mat(ss.D))
        primary = ss
    else:
        rec.update(A=None, B=None, C=None, D=None)
        primary = tf
    num, den = tf_coeffs(tf)
    rec["num"], rec["den"] = vec(num), vec(den)
    poles = primary.poles()
    rec["poles"] = roots_list(poles)
    rec["zeros"] = roots_list(tf.zeros())
    rec["dcgain"] = float(np.real(capture(rec, ct.dcgain, primary)))

    tfinal, dt = default_grid(primary)
    rec["default_tfinal"], rec["default_dt"] = tfinal, dt
    rec["t"] = vec(t)
    rec["step_y"] = vec(capture(rec, ct.step_response, primary, T=t).outputs)
    rec["impulse_y"] = vec(capture(rec, ct.impulse_response, primary, T=t).outputs)
    do_step_info(rec, primary, t)

    ts = sample_time(poles)
    rec["ts"] = ts
    for method in ("zoh", "tustin"):
        d = {}
        if ss is not None:
            dss = capture(rec, ct.c2d, ss, ts, method)
            d.update(A=mat(dss.A), B=mat(dss.B), C=mat(dss.C), D=mat(dss.D))
        else:
            d.update(A=None, B=None, C=None, D=None)
        dtf = capture(rec, ct.c2d, tf, ts, method)
        dn, dd = tf_coeffs(dtf)
        d["num"], d["den"] = vec(dn), vec(dd)
        rec[method] = d

    g = np.atleast_1d(tf(1j * OMEGA))
    rec["freq"] = {"omega": vec(OMEGA), "re": vec(g.real), "im": vec(g.imag)}
    if not rec.get("warnings"):
        rec.pop("warnings", None)
    return rec


def rejection_reason(sys_):
    p = sys_.poles()
    if np.max(p.real) >= MAX_REAL_POLE:
        return "max Re(p) = %.3g >= %g" % (np.max(p.real), MAX_REAL_POLE)
    mags = np.abs(p)
    if np.min(mags) == 0 or np.max(mags) / np.min(mags) > MAX_POLE_RATIO:
        return "pole magnitude ratio %.3g > %g" % (np.max(mags) / np.min(mags),
                                                   MAX_POLE_RATIO)
    return None


def numerator_problem(sys_):
    """Reject channels whose ss2tf numerator is zero or has a round-off leading term.

    When C B (etc.) vanishes structurally (rss masks out entries of B and C), ss2tf
    returns a leading numerator coefficient of pure round-off (~1e-15) instead of an
    exact zero, giving a spurious zero near 1e14; such systems make poor fixtures.
    """
    for i in range(sys_.noutputs):
        for j in range(sys_.ninputs):
            num, _ = tf_coeffs(ct.ss2tf(sys_[i, j]))
            big = np.max(np.abs(num))
            if not big > 1e-12:
                return "channel (%d, %d): transfer function numerator is identically zero" % (i, j)
            if abs(num[0]) < NUM_LEADING_RTOL * big:
                return ("channel (%d, %d): round-off leading numerator coefficient %.3g "
                        "(relative %.3g < %g)" % (i, j, num[0], abs(num[0]) / big, NUM_LEADING_RTOL))
    return None


def draw_random(slot, n, outputs, inputs, strictly_proper, need_nonzero_d):
    """Seeded rss draw with resampling; returns (sys, seed, rejected)."""
    rejected = []
    attempt = 0
    while True:
        seed = slot + 100 * attempt
        attempt += 1
        np.random.seed(seed)
        s = ct.rss(n, outputs, inputs, strictly_proper=strictly_proper)
        reason = rejection_reason(s)
        if reason is None and need_nonzero_d and not np.any(s.D != 0):
            reason = "D == 0 (wanted a non-strictly-proper system)"
        if reason is None:
            reason = numerator_problem(s)
        if reason is None:
            return s, seed, rejected
        rejected.append({"seed": seed, "reason": reason})
        if attempt > 1000:
            raise RuntimeError("could not draw an acceptable system for slot %d" % slot)


def random_siso():
    out = []
    for k in range(N_RANDOM_SISO):
        n = k % 8 + 1
        strictly_proper = (k % 3 != 2)
        ss, seed, rejected = draw_random(k, n, 1, 1, strictly_proper,
                                         need_nonzero_d=not strictly_proper)
        tf = ct.ss2tf(ss)
        tfinal, _ = default_grid(ss)
        t = np.linspace(0, tfinal, N_T_RANDOM_SISO)
        extra = {"seed": seed, "order": n, "strictly_proper": strictly_proper}
        if rejected:
            extra["rejected_seeds"] = rejected
        out.append(siso_record("rss_s%d_n%d" % (seed, n), ss, tf, t, extra))
    return out


# ---------------------------------------------------------------------------
# Named plants
# ---------------------------------------------------------------------------

def pendulum_tfs():
    """Derive alpha/V and theta/V of the rotary pendulum with sympy.

    a th'' - b al'' + e th' = f V ;  -b th'' + c al'' - d al = 0  (zero ICs).
    """
    s = sp.symbols("s")
    a_, b_, c_, d_, e_, f_ = sp.symbols("a b c d e f", positive=True)
    Th, Al, V = sp.symbols("Theta Alpha V")
    eqs = [sp.Eq(a_ * s**2 * Th - b_ * s**2 * Al + e_ * s * Th, f_ * V),
           sp.Eq(-b_ * s**2 * Th + c_ * s**2 * Al - d_ * Al, 0)]
    sol = sp.solve(eqs, [Th, Al], dict=True)[0]
    G_alpha_sym = sp.factor(sp.cancel(sol[Al] / V))
    G_theta_sym = sp.factor(sp.cancel(sol[Th] / V))

    R = sp.Rational
    P = dict(Beq=R("0.004"), g=R("9.81"), Jeq=R("0.0035842"), Jm=R("3.87e-7"),
             Kg=R(70), Km=R("0.00767"), Kt=R("0.00767"), L=R("0.1675"),
             m=R("0.125"), r=R("0.215"), Rm=R("2.6"), eta_g=R("0.9"),
             eta_m=R("0.69"))
    vals = {
        a_: P["Jeq"] + P["m"] * P["r"]**2 + P["eta_g"] * P["Kg"]**2 * P["Jm"],
        b_: P["r"] * P["m"] * P["L"],
        c_: R(4, 3) * P["m"] * P["L"]**2,
        d_: P["m"] * P["g"] * P["L"],
        e_: P["Beq"] + P["eta_m"] * P["eta_g"] * P["Kt"] * P["Kg"]**2 * P["Km"] / P["Rm"],
        f_: P["eta_m"] * P["eta_g"] * P["Kt"] * P["Kg"] / P["Rm"],
    }
    result = {}
    for key, G in (("alpha", G_alpha_sym), ("theta", G_theta_sym)):
        Gn = sp.cancel(G.subs(vals))
        nn, dd = sp.fraction(Gn)
        num = [float(c) for c in sp.Poly(nn, s).all_coeffs()]
        den = [float(c) for c in sp.Poly(dd, s).all_coeffs()]
        result[key] = (num, den, str(G))
    return result


def named_plants():
    out = []

    # 1. DC motor speed: K / (L J s^2 + (B L + R J) s + B R + K^2)
    J, B, K, Rr, L = 0.01, 0.1, 0.01, 1.0, 0.5
    num, den = monic([K], [L * J, B * L + Rr * J, B * Rr + K**2])
    out.append(siso_record("dc_motor", None, ct.tf(num, den), np.linspace(0, 5, 5001),
                           {"source_tf": "K/(L*J*s^2+(B*L+R*J)*s+B*R+K^2), J=0.01 B=0.1 K=0.01 R=1 L=0.5"}))

    # 2. Closed-loop AVR with KA = 10
    KA = 10.0
    num, den = monic([25 * KA, 25 * KA * 20],
                     [1, 33.5, 307.5, 775, 500 + 500 * KA])
    out.append(siso_record("avr_ka10_closed", None, ct.tf(num, den),
                           np.linspace(0, 30, 30001),
                           {"source_tf": "25*KA*(s+20)/(s^4+33.5s^3+307.5s^2+775s+500+500*KA), KA=10"}))

    # 3. Beam: (0.315/0.33) / (s^2 + s/0.33)   (integrator -> dcgain inf)
    num, den = monic([0.315 / 0.33], [1, 1 / 0.33, 0])
    out.append(siso_record("beam", None, ct.tf(num, den), np.linspace(0, 10, 1001),
                           {"source_tf": "(0.315/0.33)/(s^2+(1/0.33)s)"}))

    # 4. Rotary pendulum (derived with sympy)
    pend = pendulum_tfs()
    for key in ("alpha", "theta"):
        pn, pd, sym = pend[key]
        num, den = monic(pn, pd)
        out.append(siso_record("pendulum_" + key, None, ct.tf(num, den),
                               np.linspace(0, 2, 501),
                               {"source_tf": ("%s(s)/V(s) = %s (sympy; a=Jeq+m r^2+eta_g Kg^2 Jm, "
                                              "b=r m L, c=4/3 m L^2, d=m g L, "
                                              "e=Beq+eta_m eta_g Kt Kg^2 Km/Rm, "
                                              "f=eta_m eta_g Kt Kg/Rm)")
                                % ("Alpha" if key == "alpha" else "Theta", sym)}))

    # 5. Quadrotor x-z channel
    num, den = monic([-4.6722, -93.3168, -393.0584], [1, 30, 284, 840, 0])
    out.append(siso_record("quad_xz", None, ct.tf(num, den), np.linspace(0, 10, 1001),
                           {"source_tf": "(-4.6722s^2-93.3168s-393.0584)/(s^4+30s^3+284s^2+840s)"}))
    return out


# ---------------------------------------------------------------------------
# MIMO records
# ---------------------------------------------------------------------------

def random_mimo():
    out = []
    for k in range(N_RANDOM_MIMO):
        n = k % 5 + 2
        slot = 50 + k           # seeds distinct from the SISO slots 0..47
        ss, seed, rejected = draw_random(slot, n, 2, 2, False, need_nonzero_d=False)
        rec = {"name": "rss_mimo_s%d_n%d" % (seed, n), "seed": seed, "order": n}
        if rejected:
            rec["rejected_seeds"] = rejected
        rec.update(A=mat(ss.A), B=mat(ss.B), C=mat(ss.C), D=mat(ss.D))
        poles = ss.poles()
        rec["poles"] = roots_list(poles)
        rec["dcgain"] = mat(np.real(capture(rec, ct.dcgain, ss)))
        tfs = []
        for i in range(2):
            row = []
            for j in range(2):
                nm, dn = tf_coeffs(ct.ss2tf(ss[i, j]))
                row.append({"num": vec(nm), "den": vec(dn)})
            tfs.append(row)
        rec["tf"] = tfs
        ts = sample_time(poles)
        rec["ts"] = ts
        for method in ("zoh", "tustin"):
            d = capture(rec, ct.c2d, ss, ts, method)
            rec[method] = {"A": mat(d.A), "B": mat(d.B), "C": mat(d.C), "D": mat(d.D)}
        tfinal, dt = default_grid(ss)
        rec["default_tfinal"], rec["default_dt"] = tfinal, dt
        t = np.linspace(0, tfinal, N_T_MIMO)
        rec["t"] = vec(t)
        y = np.asarray(capture(rec, ct.step_response, ss, T=t).outputs)
        assert y.shape == (2, 2, N_T_MIMO), y.shape
        rec["step_y"] = [[vec(y[i, j]) for j in range(2)] for i in range(2)]
        if not rec.get("warnings"):
            rec.pop("warnings", None)
        out.append(rec)
    return out


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------

def main():
    meta = {
        "generator": "tools/gen_lti_fixtures.py",
        "python": platform.python_version(),
        "control": ct.__version__,
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "sympy": sp.__version__,
        "conventions": ("polynomials in descending powers; TF den monic; complex as [re, im]; "
                        "roots sorted by (re, im) ascending; matrices as lists of rows; "
                        "non-finite floats as \"inf\"/\"-inf\"/\"nan\""),
        "default_time_grid": ("control.timeresp._ideal_tfinal_and_dt(sys, is_step=True) -> "
                              "(tfinal, dt); random systems use np.linspace(0, tfinal, N) with "
                              "N = %d (SISO) / %d (MIMO)" % (N_T_RANDOM_SISO, N_T_MIMO)),
        "random_systems": ("np.random.seed(seed); control.rss(n, p, m, strictly_proper=...). "
                           "Rejected (seed += 100) if max Re(p) >= %g, max|p|/min|p| > %g, "
                           "(non-strictly-proper SISO slots) D == 0, or any channel's ss2tf "
                           "numerator is zero or has |num[0]| < %g * max|num| (round-off "
                           "leading term); rejected seeds are listed per record"
                           % (MAX_REAL_POLE, MAX_POLE_RATIO, NUM_LEADING_RTOL)),
        "ts": "0.1 * min(1/|p|) over poles with |p| > 0, rounded to 3 significant digits",
        "freq": "TF evaluated at s = 1j*omega, omega = np.logspace(-2, 2, 10)",
        "step_info": ("control.step_info(sys, T=t) with defaults SettlingTimeThreshold=0.02, "
                      "RiseTimeLimits=(0.1, 0.9); null + step_info_error if it raised"),
        "impulse_note": ("control.impulse_response omits the Dirac term when D != 0 "
                         "(python-control warns; see per-record 'warnings')"),
    }
    siso = random_siso() + named_plants()
    mimo = random_mimo()

    dumps = lambda o: json.dumps(sanitize(o), allow_nan=False, separators=(",", ":"))
    text = ('{"meta":' + json.dumps(sanitize(meta), allow_nan=False, indent=1) +
            ',\n"siso":[\n' + ",\n".join(dumps(r) for r in siso) +
            '\n],\n"mimo":[\n' + ",\n".join(dumps(r) for r in mimo) + "\n]}\n")
    json.loads(text)  # sanity check
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as fh:
        fh.write(text)

    # Summary / sanity checks on stdout.
    print("wrote %s (%d bytes): %d SISO, %d MIMO" % (OUT, len(text.encode()), len(siso), len(mimo)))
    for r in siso:
        if not r["name"].startswith("rss_"):
            print(r["name"], "dcgain", r["dcgain"], "default", r["default_tfinal"],
                  r["default_dt"], "ts", r["ts"])
            print("   step_info", r["step_info"], r.get("step_info_error", ""))
            if "warnings" in r:
                print("   warnings", r["warnings"])
    avr = next(r for r in siso if r["name"] == "avr_ka10_closed")
    print("AVR check: overshoot %.3f %% (expect ~82.8), peak time %.4f s (expect ~0.77)"
          % (avr["step_info"]["Overshoot"], avr["step_info"]["PeakTime"]))
    nan_recs = [r["name"] for r in siso if r.get("step_info_note") or r.get("step_info_error")]
    print("records with non-finite/erroring step_info:", nan_recs)
    warn_recs = [r["name"] for r in siso + mimo if r.get("warnings")]
    print("records with warnings:", len(warn_recs))
    resampled = [(r["name"], r["rejected_seeds"]) for r in siso + mimo if r.get("rejected_seeds")]
    print("resampled:", resampled)
    return 0


if __name__ == "__main__":
    sys.exit(main())
