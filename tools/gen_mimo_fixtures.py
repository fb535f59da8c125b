"""Generate reference fixtures for kendali's MIMO state-space analysis.

What it generates
-----------------
``tests/fixtures/mimo.json`` (path relative to the repository root), containing:

* ``meta``  -- library versions, seeds, conventions, the reference methods and the
  worst value of every self-check listed below.
* ``hinf``  -- 24 continuous stable MIMO systems (20 ``control.rss(n, p, m)`` draws,
  n = 2..10, p, m in 1..3, square and non-square, 10 with D != 0, plus 4 lightly
  damped systems with pole pairs of damping ratio 0.01..0.05) and 9 discrete stable
  ones (8 ``control.drss(n, p, m, dt=0.1)`` draws plus one lightly damped), each with
  the H-infinity norm and its peak frequency.  Reference: sigma_max(G(jw)) on a dense
  grid, the top 5 local maxima refined by ``scipy.optimize.minimize_scalar``
  (bounded), the value at w = inf (sigma_max(D)) compared; cross-checked with the
  Hamiltonian imaginary-axis-eigenvalue test just above / below the norm
  (``check_above`` / ``check_below``; for discrete systems on the bilinear image).
* ``h2``    -- the 24 continuous systems with D set to 0 and the 9 discrete ones
  (D kept): H2 norm from the controllability Gramian (scipy Lyapunov solvers),
  cross-checked with the observability Gramian (``check_obs``) and recomputed with
  the Gramian solved in mpmath at 30 digits (``h2_mp``, ``check_mp``; scipy's value is
  off by up to ~6e-11 relative for strongly non-normal A, so prefer ``h2_mp``).
* ``hsv``   -- 17 stable systems (13 continuous, 3 discrete from the sets above, and
  one non-minimal continuous system with an uncontrollable state): Hankel singular
  values by the square-root method in mpmath (Gramians from the Kronecker form of the
  Lyapunov equations), 30 digits, verified against a 50-digit recomputation.
* ``zeros`` -- 29 systems with known invariant zeros: (a) square with D invertible,
  (b) square strictly proper with C B invertible, (c) tall [G; F G], (d) wide duals
  of (c), (e) generic non-square systems with no finite zeros, (f) SISO systems in
  controllable canonical form built from transfer functions with chosen zeros.
* ``damp``  -- 8 continuous and 6 discrete systems with ``control.damp`` output
  (integrator, pole at z = 1, pole at z = 0, negative real z pole, real and complex
  poles, unstable poles), in python-control's order and sorted.

Conventions: matrices as lists of rows; complex numbers as [re, im]; root and
eigenvalue lists sorted by (re, im) ascending (conjugate pairs written exactly
conjugate, real roots with im = 0.0 exactly); floats written with full (round-trip)
precision; non-finite floats as the strings "inf", "-inf", "nan"; "dt" is null for
continuous systems; a peak frequency at infinity is the string "inf".

Randomness: ``control.rss`` / ``control.drss`` draw from numpy's legacy global
generator, so each of those calls is preceded by ``np.random.seed(seed)``; every other
random quantity (lightly damped systems, F matrices, the non-minimal system, D
matrices of the zeros cases) comes from ``np.random.default_rng(seed)`` created per
case.  Rejected draws (seed + 1000 per retry) are listed per record.  The output is
deterministic.

How to run (from the repository root)
-------------------------------------
    OPENBLAS_NUM_THREADS=1 python tools/gen_mimo_fixtures.py

(the script also sets OPENBLAS_NUM_THREADS=1 itself before importing numpy).
slycot is NOT required (and was not installed): every reference is computed with
numpy / scipy / mpmath directly.  Runtime: about 30 s.

Versions used to produce the committed fixture
----------------------------------------------
python-control 0.10.2, scipy 1.17.1, numpy 2.4.6, mpmath 1.3.0 (the exact versions
are also recorded in the fixture's "meta" object).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import warnings  # noqa: E402
from fractions import Fraction  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.linalg as sla  # noqa: E402
from scipy.optimize import minimize_scalar  # noqa: E402
import mpmath  # noqa: E402
from mpmath import mp  # noqa: E402

import control as ct  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "tests", "fixtures", "mimo.json")

DT_DISCRETE = 0.1
N_LOG_CONT = 40000          # log-grid points for continuous H-inf
N_LIN_DISC = 20000          # linear-grid points for discrete H-inf
N_LOG_DISC = 20000          # log-grid points for discrete H-inf
N_REFINE = 5                # local maxima refined
MAX_POLE_RATIO = 1e4        # max|p| / min|p| limit for random draws
MAX_REAL_POLE = -1e-2       # continuous random draws: max Re(p) below this
MAX_DISC_RADIUS = 0.99      # discrete random draws: max |p| below this
MIN_POLE_SEP = 1e-6         # relative pole separation (repeated poles rejected)
HSV_DPS = 30
HSV_CHECK_DPS = 50
HSV_ZERO_REL = 1e-10        # HSV below this * hsv_max at 30 digits reported as 0.0
HSV_MIN_RATIO = 1e-9        # random systems with hsv_min/hsv_max below this skipped
ZERO_DPS = 40
H2_DPS = 30
QUANT = 2.0 ** -12          # C, D of zeros base systems are multiples of this

CHECKS = {}                 # worst self-check values, copied into meta


def note_check(key, value, worst=max):
    value = float(value)
    CHECKS[key] = value if key not in CHECKS else worst(CHECKS[key], value)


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


def cpair(z):
    z = complex(z)
    return [float(z.real), float(z.imag)]


def roots_list(r):
    r = np.atleast_1d(np.asarray(r, dtype=complex))
    return [[float(z.real), float(z.imag)]
            for z in sorted(r, key=lambda z: (z.real, z.imag))]


def sys_fields(A, B, C, D):
    return {"A": mat(A), "B": mat(B), "C": mat(C), "D": mat(D)}


# ---------------------------------------------------------------------------
# System generation
# ---------------------------------------------------------------------------

def pole_problem(A, dt):
    p = np.linalg.eigvals(A)
    mags = np.abs(p)
    if dt is None:
        if np.max(p.real) >= MAX_REAL_POLE:
            return "max Re(p) = %.3g >= %g" % (np.max(p.real), MAX_REAL_POLE)
        if np.max(mags) / np.min(mags) > MAX_POLE_RATIO:
            return "pole magnitude ratio %.3g > %g" % (np.max(mags) / np.min(mags),
                                                       MAX_POLE_RATIO)
    else:
        if np.max(mags) >= MAX_DISC_RADIUS:
            return "max |p| = %.4g >= %g" % (np.max(mags), MAX_DISC_RADIUS)
        if np.min(np.abs(p + 1)) < 1e-2:
            return "pole within 1e-2 of z = -1"
    scale = max(1.0, np.max(mags))
    for i in range(len(p)):
        for j in range(i + 1, len(p)):
            if abs(p[i] - p[j]) < MIN_POLE_SEP * scale:
                return "repeated pole %.6g%+.6gj" % (p[i].real, p[i].imag)
    return None


def draw_rss(slot, n, p, m, want_d, dt=None, extra_check=None):
    """Seeded rss/drss draw with resampling; returns (A, B, C, D, seed, rejected).

    want_d: True -> strictly_proper=False and D != 0 required;
            False -> strictly_proper=True (D = 0).
    """
    rejected = []
    for attempt in range(1000):
        seed = slot + 1000 * attempt
        np.random.seed(seed)
        if dt is None:
            s = ct.rss(n, p, m, strictly_proper=not want_d)
        else:
            s = ct.drss(n, p, m, strictly_proper=not want_d, dt=dt)
        A, B, C, D = (np.array(s.A), np.array(s.B), np.array(s.C), np.array(s.D))
        reason = pole_problem(A, dt)
        if reason is None and want_d and not np.any(D != 0):
            reason = "D == 0 (wanted D != 0)"
        if reason is None and (not np.any(B != 0, axis=0).all()
                               or not np.any(C != 0, axis=1).all()):
            reason = "a zero column of B or zero row of C"
        if reason is None and extra_check is not None:
            reason = extra_check(A, B, C, D)
        if reason is None:
            return A, B, C, D, seed, rejected
        rejected.append({"seed": seed, "reason": reason})
    raise RuntimeError("no acceptable draw for slot %d" % slot)


def real_block_diag(poles):
    """Real block-diagonal matrix with the given poles (pairs given once, im > 0)."""
    blocks = []
    for z in poles:
        z = complex(z)
        if z.imag == 0:
            blocks.append(np.array([[z.real]]))
        else:
            blocks.append(np.array([[z.real, z.imag], [-z.imag, z.real]]))
    return sla.block_diag(*blocks)


def lightly_damped(seed, n, p, m, zetas, with_d, dt=None):
    """Random system with len(zetas) lightly damped pole pairs (rng = default_rng(seed)).

    Continuous poles: pairs -zeta*wn +- j*wn*sqrt(1-zeta^2) (wn = exp(N(0.5, 0.7)),
    spread apart), remaining poles real -exp(N(0, 1)).  Discrete: z = exp(s*dt).
    A = T^{-1} diag_blocks T with a random T of condition number < 50.
    """
    rng = np.random.default_rng(seed)
    poles = []
    wns = []
    for k, zeta in enumerate(zetas):
        wn = float(np.exp(rng.normal(0.5, 0.7))) * (1 + 2 * k)
        wns.append(wn)
        poles.append(complex(-zeta * wn, wn * math.sqrt(1 - zeta ** 2)))
    while sum(1 if z.imag == 0 else 2 for z in poles) < n:
        poles.append(complex(-float(np.exp(rng.normal())), 0.0))
    if dt is not None:
        poles = [np.exp(z * dt) for z in poles]
    L = real_block_diag(poles)
    assert L.shape == (n, n)
    while True:
        T = rng.standard_normal((n, n))
        if np.linalg.cond(T) < 50:
            break
    A = np.linalg.solve(T, L @ T)
    B = rng.standard_normal((n, m))
    C = rng.standard_normal((p, n))
    D = rng.standard_normal((p, m)) if with_d else np.zeros((p, m))
    return A, B, C, D, {"designed_zetas": list(zetas), "designed_wn": wns}


# ---------------------------------------------------------------------------
# H-infinity
# ---------------------------------------------------------------------------

def sigma_max_at(A, B, C, D, x):
    """sigma_max(C (xI - A)^{-1} B + D) for an array of complex x (batched)."""
    x = np.atleast_1d(np.asarray(x, dtype=complex))
    n = A.shape[0]
    out = np.empty(x.size)
    I = np.eye(n)
    for k0 in range(0, x.size, 4000):
        xs = x[k0:k0 + 4000]
        M = xs[:, None, None] * I[None] - A[None]
        X = np.linalg.solve(M, np.broadcast_to(B.astype(complex), (xs.size,) + B.shape))
        G = C[None] @ X + D[None]
        out[k0:k0 + xs.size] = np.linalg.svd(G, compute_uv=False)[:, 0]
    return out


def hinf_reference(A, B, C, D, dt):
    """H-inf norm by grid + bounded refinement; returns (value, peak_w, info)."""
    p = np.linalg.eigvals(A)
    if dt is None:
        mags = np.abs(p)
        grid = np.logspace(np.log10(1e-4 * mags.min()), np.log10(1e4 * mags.max()),
                           N_LOG_CONT)
        extra = np.concatenate([[0.0], np.abs(p.imag), mags])
        w = np.unique(np.concatenate([grid, extra]))
        to_x = lambda ww: 1j * np.asarray(ww)
    else:
        wmax = math.pi / dt
        w_p = np.abs(np.angle(p)) / dt
        w = np.unique(np.concatenate([np.linspace(0, wmax, N_LIN_DISC),
                                      np.logspace(np.log10(wmax) - 6, np.log10(wmax),
                                                  N_LOG_DISC), w_p]))
        w = w[(w >= 0) & (w <= wmax)]
        to_x = lambda ww: np.exp(1j * np.asarray(ww) * dt)
    s = sigma_max_at(A, B, C, D, to_x(w))
    N = w.size
    left = np.concatenate([[-np.inf], s[:-1]])
    right = np.concatenate([s[1:], [-np.inf]])
    idx = np.nonzero((s >= left) & (s >= right))[0]
    idx = idx[np.argsort(-s[idx])][:N_REFINE]
    best_v, best_w = -1.0, None
    for i in idx:
        lo, hi = w[max(i - 1, 0)], w[min(i + 1, N - 1)]
        f = lambda ww: -sigma_max_at(A, B, C, D, to_x(ww))[0]
        res = minimize_scalar(f, bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-14 * max(w[i], hi), "maxiter": 2000})
        for vv, ww in ((-res.fun, res.x), (s[i], w[i])):
            if vv > best_v:
                best_v, best_w = float(vv), float(ww)
    # sigma(G)^2 is even in w (and symmetric about pi/dt for discrete), so a peak at an
    # end of the interval has zero slope: the bounded search may return a point a hair
    # inside with a value equal up to rounding.  Snap to the end point in that case.
    ends = [0] if dt is None else [0, N - 1]
    for e in ends:
        near = best_w <= w[1] if e == 0 else best_w >= w[N - 2]
        if near and best_v - s[e] <= 1e-14 * best_v:
            best_v, best_w = float(s[e]), float(w[e])
    info = {"grid_points": int(N), "grid_max": float(s.max())}
    if dt is None:
        d_inf = float(np.linalg.svd(D, compute_uv=False)[0]) if D.size else 0.0
        if d_inf >= best_v:
            return d_inf, float("inf"), info
    return best_v, best_w, info


def hamiltonian_min_ratio(A, B, C, D, gamma):
    """min |Re lambda| / |lambda| over eigenvalues of the Bruinsma-Steinbuch H(gamma)."""
    p, m = D.shape
    R = D.T @ D - gamma ** 2 * np.eye(m)
    S = D @ D.T - gamma ** 2 * np.eye(p)
    Ri = np.linalg.inv(R)
    Si = np.linalg.inv(S)
    H = np.block([[A - B @ Ri @ D.T @ C, -gamma * B @ Ri @ B.T],
                  [gamma * C.T @ Si @ C, -A.T + C.T @ D @ Ri @ B.T]])
    ev = np.linalg.eigvals(H)
    return float(np.min(np.abs(ev.real) / np.abs(ev)))


def bilinear_image(A, B, C, D):
    """Continuous system with G_c(s) = G_d((1+s)/(1-s)) (same H-inf norm)."""
    n = A.shape[0]
    Ki = np.linalg.inv(A + np.eye(n))
    Ac = Ki @ (A - np.eye(n))
    Bc = math.sqrt(2) * Ki @ B
    Cc = math.sqrt(2) * C @ Ki
    Dc = D - C @ Ki @ B
    return Ac, Bc, Cc, Dc


def hinf_record(name, A, B, C, D, dt, extra):
    p, m = D.shape
    val, wpk, info = hinf_reference(A, B, C, D, dt)
    rec = {"name": name, "n": A.shape[0], "p": p, "m": m, "dt": dt}
    rec.update(sys_fields(A, B, C, D))
    rec["hinf"] = val
    rec["peak_frequency"] = wpk
    rec["method"] = ("grid(%d pts)+bounded refine of top %d maxima%s"
                     % (info["grid_points"], N_REFINE,
                        "; w=inf value sigma_max(D)" if dt is None else ""))
    if dt is None:
        Ah, Bh, Ch, Dh = A, B, C, D
    else:
        Ah, Bh, Ch, Dh = bilinear_image(A, B, C, D)
        # the map is exact: check G_d(e^{jw dt}) == G_c(j tan(w dt / 2))
        wt = 0.37 / dt
        g1 = sigma_max_at(A, B, C, D, np.exp(1j * wt * dt))[0]
        g2 = sigma_max_at(Ah, Bh, Ch, Dh, 1j * math.tan(wt * dt / 2))[0]
        assert abs(g1 - g2) < 1e-12 * g1, (g1, g2)
    rec["check_above"] = hamiltonian_min_ratio(Ah, Bh, Ch, Dh, val * (1 + 1e-8))
    rec["check_below"] = hamiltonian_min_ratio(Ah, Bh, Ch, Dh, val * (1 - 1e-6))
    note_check("hinf_check_above_min", rec["check_above"], min)
    note_check("hinf_check_below_max", rec["check_below"], max)
    note_check("hinf_refine_gain_over_grid_max_rel", (val - info["grid_max"]) / val, max)
    rec.update(extra)
    return rec


CONT_TABLE = [  # (n, p, m, D != 0)
    (2, 1, 1, False), (3, 2, 1, True), (4, 1, 2, False), (5, 2, 2, True),
    (6, 3, 2, False), (7, 2, 3, True), (8, 3, 3, False), (9, 1, 3, True),
    (10, 3, 1, False), (2, 2, 2, True), (3, 3, 1, False), (4, 2, 3, True),
    (5, 1, 1, True), (6, 2, 1, False), (7, 3, 2, True), (8, 1, 2, False),
    (9, 2, 2, True), (10, 2, 3, False), (4, 3, 3, True), (6, 1, 3, False),
]
LIGHT_TABLE = [  # (seed, n, p, m, zetas, D != 0)
    (501, 4, 2, 2, (0.01,), False),
    (502, 6, 1, 2, (0.02,), True),
    (503, 5, 3, 1, (0.05, 0.03), False),
    (504, 8, 2, 3, (0.01, 0.04), True),
]
DISC_TABLE = [  # (n, p, m, D != 0), drss with dt = DT_DISCRETE
    (2, 1, 1, False), (3, 2, 1, True), (4, 1, 2, False), (5, 2, 2, True),
    (6, 3, 2, True), (7, 2, 3, False), (8, 1, 3, True), (3, 2, 2, False),
]
DISC_LIGHT = (601, 4, 2, 2, (0.02,), True)


def build_systems():
    cont, disc = [], []
    for k, (n, p, m, wd) in enumerate(CONT_TABLE):
        A, B, C, D, seed, rej = draw_rss(k + 1, n, p, m, wd)
        ex = {"seed": seed, "generator": "np.random.seed(seed); control.rss(%d, %d, %d, "
              "strictly_proper=%s)" % (n, p, m, not wd)}
        if rej:
            ex["rejected_seeds"] = rej
        cont.append(("rss_c%d_n%d_p%d_m%d" % (seed, n, p, m), A, B, C, D, ex))
    for seed, n, p, m, zetas, wd in LIGHT_TABLE:
        A, B, C, D, ex = lightly_damped(seed, n, p, m, zetas, wd)
        ex.update(seed=seed, generator="lightly_damped (default_rng(seed))")
        cont.append(("light_c%d_n%d_p%d_m%d" % (seed, n, p, m), A, B, C, D, ex))
    for k, (n, p, m, wd) in enumerate(DISC_TABLE):
        A, B, C, D, seed, rej = draw_rss(101 + k, n, p, m, wd, dt=DT_DISCRETE)
        ex = {"seed": seed, "generator": "np.random.seed(seed); control.drss(%d, %d, %d, "
              "strictly_proper=%s, dt=%g)" % (n, p, m, not wd, DT_DISCRETE)}
        if rej:
            ex["rejected_seeds"] = rej
        disc.append(("drss_d%d_n%d_p%d_m%d" % (seed, n, p, m), A, B, C, D, ex))
    seed, n, p, m, zetas, wd = DISC_LIGHT
    A, B, C, D, ex = lightly_damped(seed, n, p, m, zetas, wd, dt=DT_DISCRETE)
    ex.update(seed=seed, generator="lightly_damped (default_rng(seed)), z = exp(s dt)")
    disc.append(("light_d%d_n%d_p%d_m%d" % (seed, n, p, m), A, B, C, D, ex))
    return cont, disc


def section_hinf(cont, disc):
    out = []
    for name, A, B, C, D, ex in cont:
        out.append(hinf_record(name, A, B, C, D, None, ex))
    for name, A, B, C, D, ex in disc:
        out.append(hinf_record(name, A, B, C, D, DT_DISCRETE, ex))
    return out


# ---------------------------------------------------------------------------
# H2
# ---------------------------------------------------------------------------

def section_h2(cont, disc):
    out = []
    for (name, A, B, C, D, ex), dt in ([(c, None) for c in cont] +
                                       [(d, DT_DISCRETE) for d in disc]):
        if dt is None:
            D = np.zeros_like(D)
            name = name + "_D0"
            Wc = sla.solve_continuous_lyapunov(A, -B @ B.T)
            Wo = sla.solve_continuous_lyapunov(A.T, -C.T @ C)
            dd = 0.0
        else:
            Wc = sla.solve_discrete_lyapunov(A, B @ B.T)
            Wo = sla.solve_discrete_lyapunov(A.T, C.T @ C)
            dd = float(np.trace(D @ D.T))
        h2 = math.sqrt(np.trace(C @ Wc @ C.T) + dd)
        h2o = math.sqrt(np.trace(B.T @ Wo @ B) + dd)
        rel = abs(h2 - h2o) / h2
        note_check("h2_obs_vs_ctrb_rel_diff", rel)
        with mp.workdps(H2_DPS):
            Am, Bm, Cm, Dm = mp_from(A), mp_from(B), mp_from(C), mp_from(D)
            Wm = mp_lyap(Am, Bm * Bm.T, dt)
            tr = mp.fsum((Cm * Wm * Cm.T)[i, i] for i in range(Cm.rows))
            tr += mp.fsum(Dm[i, j] ** 2 for i in range(Dm.rows) for j in range(Dm.cols))
            h2mp = float(mp.sqrt(tr))
        rel_mp = abs(h2 - h2mp) / h2mp
        note_check("h2_scipy_vs_mpmath_rel_diff", rel_mp)
        rec = {"name": name, "dt": dt}
        rec.update(sys_fields(A, B, C, D))
        rec["h2"] = h2
        rec["check_obs"] = rel
        rec["h2_mp"] = h2mp
        rec["check_mp"] = rel_mp
        rec["seed"] = ex["seed"]
        out.append(rec)
    return out


# ---------------------------------------------------------------------------
# Hankel singular values (mpmath)
# ---------------------------------------------------------------------------

def mp_from(M):
    M = np.atleast_2d(np.asarray(M, dtype=float))
    return mp.matrix([[mp.mpf(float(v)) for v in row] for row in M])


def mp_lyap(A, Q, dt):
    """Solve A W + W A^T + Q = 0 (dt None) or A W A^T - W + Q = 0 by Kronecker form."""
    n = A.rows
    N = n * n
    K = mp.zeros(N, N)
    # vec is column-major: vec(W)[i + n*j] = W[i, j]
    for j in range(n):
        for i in range(n):
            r = i + n * j
            for l in range(n):
                for k in range(n):
                    c = k + n * l
                    if dt is None:
                        v = (A[i, k] if l == j else 0) + (A[j, l] if k == i else 0)
                    else:
                        v = A[i, k] * A[j, l] - (1 if (k == i and l == j) else 0)
                    if v:
                        K[r, c] = v
    rhs = mp.matrix(N, 1)
    for j in range(n):
        for i in range(n):
            rhs[i + n * j] = -Q[i, j]
    w = mp.lu_solve(K, rhs)
    W = mp.matrix(n, n)
    for j in range(n):
        for i in range(n):
            W[i, j] = (w[i + n * j] + w[j + n * i]) / 2
    return W


def mp_sqrt_factor(W):
    """L with W = L L^T from the symmetric eigendecomposition (no Cholesky)."""
    E, Q = mp.eigsy(W)
    n = W.rows
    L = mp.matrix(n, n)
    for j in range(n):
        s = mp.sqrt(E[j]) if E[j] > 0 else mp.mpf(0)
        for i in range(n):
            L[i, j] = Q[i, j] * s
    return L


def hsv_mp(A, B, C, dt, dps):
    with mp.workdps(dps):
        Am, Bm, Cm = mp_from(A), mp_from(B), mp_from(C)
        Wc = mp_lyap(Am, Bm * Bm.T, dt)
        Wo = mp_lyap(Am.T, Cm.T * Cm, dt)
        Lc = mp_sqrt_factor(Wc)
        Lo = mp_sqrt_factor(Wo)
        sv = mp.svd_r(Lo.T * Lc, compute_uv=False)
        vals = sorted([sv[i] for i in range(sv.rows)], reverse=True)
        return [mp.mpf(v) for v in vals]


def nonminimal_system(seed):
    """5 states, state 2 (0-based) uncontrollable: exact zero structure in A and B."""
    rng = np.random.default_rng(seed)
    n, p, m = 5, 2, 2
    L = real_block_diag([complex(-0.7, 1.9), complex(-2.2, 0.8)])
    while True:
        T = rng.standard_normal((4, 4))
        if np.linalg.cond(T) < 50:
            break
    A = np.zeros((n, n))
    A[:4, :4] = np.linalg.solve(T, L @ T)       # controllable part (4 states)
    A[:4, 4] = rng.standard_normal(4)            # coupling from the uncontrollable state
    A[4, 4] = -0.9                               # uncontrollable mode
    B = np.zeros((n, m))
    B[:4] = rng.standard_normal((4, m))
    C = rng.standard_normal((p, n))
    D = np.zeros((p, m))
    perm = [0, 1, 4, 2, 3]                       # move the uncontrollable state to 2
    P = np.eye(n)[perm]
    A = P @ A @ P.T
    B = P @ B
    C = C @ P.T
    return A, B, C, D


def section_hsv(cont, disc):
    out = []
    cands = ([(c, None) for c in cont if c[1].shape[0] <= 8][:20] +
             [(d, DT_DISCRETE) for d in disc if d[1].shape[0] <= 8][:6])
    n_cont = n_disc = 0
    skipped = []
    for (name, A, B, C, D, ex), dt in cands:
        if (dt is None and n_cont >= 13) or (dt is not None and n_disc >= 3):
            continue
        v30 = hsv_mp(A, B, C, dt, HSV_DPS)
        if v30[-1] < HSV_MIN_RATIO * v30[0]:
            skipped.append({"name": name, "hsv_min_over_max": float(v30[-1] / v30[0])})
            continue
        v50 = hsv_mp(A, B, C, dt, HSV_CHECK_DPS)
        rel = max(float(abs(a - b) / b) for a, b in zip(v30, v50))
        note_check("hsv_30_vs_50_digits_rel", rel)
        rec = {"name": name, "dt": dt}
        rec.update(sys_fields(A, B, C, D))
        rec["hsv"] = [float(v) for v in v30]
        rec["check_50dps_rel"] = rel
        rec["seed"] = ex["seed"]
        # numpy/scipy float cross-check (informational)
        if dt is None:
            Wc = sla.solve_continuous_lyapunov(A, -B @ B.T)
            Wo = sla.solve_continuous_lyapunov(A.T, -C.T @ C)
        else:
            Wc = sla.solve_discrete_lyapunov(A, B @ B.T)
            Wo = sla.solve_discrete_lyapunov(A.T, C.T @ C)
        hf = np.sort(np.sqrt(np.abs(np.linalg.eigvals(Wc @ Wo))))[::-1]
        note_check("hsv_float_eig_vs_ref_rel_to_max",
                   np.max(np.abs(hf - np.array(rec["hsv"]))) / rec["hsv"][0])
        out.append(rec)
        if dt is None:
            n_cont += 1
        else:
            n_disc += 1
    # non-minimal system
    seed = 701
    A, B, C, D = nonminimal_system(seed)
    v30 = hsv_mp(A, B, C, None, HSV_DPS)
    v50 = hsv_mp(A, B, C, None, HSV_CHECK_DPS)
    small30 = float(v30[-1] / v30[0])
    small50 = float(v50[-1] / v50[0])
    assert small30 < HSV_ZERO_REL and small50 < 1e-20, (small30, small50)
    hsv = [float(v) for v in v30[:-1]] + [0.0]
    rel = max(float(abs(a - b) / b) for a, b in zip(v30[:-1], v50[:-1]))
    note_check("hsv_30_vs_50_digits_rel", rel)
    rec = {"name": "nonminimal_c%d_n5_p2_m2" % seed, "dt": None}
    rec.update(sys_fields(A, B, C, D))
    rec["hsv"] = hsv
    rec["check_50dps_rel"] = rel
    rec["seed"] = seed
    rec["note"] = ("state 2 is uncontrollable (row 2 of B is exactly 0, A[2, j] = 0 for "
                   "j != 2): the last HSV is exactly 0; computed %.3g (30 digits) and "
                   "%.3g (50 digits) relative to hsv_max, reported as 0.0"
                   % (small30, small50))
    out.append(rec)
    for r in out:
        assert all(r["hsv"][i] >= r["hsv"][i + 1] for i in range(len(r["hsv"]) - 1))
    return out, skipped


# ---------------------------------------------------------------------------
# Invariant zeros
# ---------------------------------------------------------------------------

def rosenbrock(A, B, C, D, z):
    n = A.shape[0]
    return np.block([[A - z * np.eye(n), B], [C, D]])


def zero_check(A, B, C, D, z):
    s = np.linalg.svd(rosenbrock(A.astype(complex), B, C, D, complex(z)), compute_uv=False)
    return float(s[-1] / s[0])


def clean_conj(zs, n_expected=None):
    """mpc list -> sorted [re, im] floats with real roots im = 0 and exact conjugates."""
    reals, pos, neg = [], [], []
    for z in zs:
        z = mp.mpc(z)
        if abs(z.imag) <= mp.mpf(10) ** (-(mp.dps - 10)) * max(1, abs(z)):
            reals.append(complex(float(z.real), 0.0))
        elif z.imag > 0:
            pos.append(z)
        else:
            neg.append(z)
    assert len(pos) == len(neg), (pos, neg)
    for z in pos:  # every positive-imag root has its conjugate
        dist = min(abs(mp.conj(z) - w) for w in neg)
        assert dist < mp.mpf(10) ** (-(mp.dps - 12)) * max(1, abs(z)), dist
    out = reals + [complex(float(z.real), float(z.imag)) for z in pos] + \
        [complex(float(z.real), -float(z.imag)) for z in pos]
    if n_expected is not None:
        assert len(out) == n_expected, (len(out), n_expected)
    return roots_list(out)


def zeros_d_invertible(A, B, C, D):
    with mp.workdps(ZERO_DPS):
        Am, Bm, Cm, Dm = mp_from(A), mp_from(B), mp_from(C), mp_from(D)
        Z = Am - Bm * mp.inverse(Dm) * Cm
        ev = mp.eig(Z, left=False, right=False)
        return clean_conj(ev, A.shape[0])


def zeros_strictly_proper(A, B, C):
    """n - m finite zeros: scipy QZ of the Rosenbrock pencil + Newton polish in mpmath.

    Cross-checked against eig of (I - B (CB)^{-1} C) A restricted to ker C (mpmath).
    """
    n, m = B.shape
    L = np.block([[A, B], [C, np.zeros((m, m))]])
    M = sla.block_diag(np.eye(n), np.zeros((m, m)))
    w = sla.eig(L, M, right=False, homogeneous_eigvals=True)
    alpha, beta = w[0], w[1]
    finite = np.abs(beta) > 1e-9 * np.abs(alpha)
    z0 = alpha[finite] / beta[finite]
    assert z0.size == n - m, (z0.size, n - m)
    with mp.workdps(ZERO_DPS):
        Am, Bm, Cm = mp_from(A), mp_from(B), mp_from(C)
        refined = []
        for z in z0:
            zz = mp.mpc(z.real, z.imag)
            for _ in range(100):
                S = mp.matrix(n + m, n + m)
                for i in range(n):
                    for j in range(n):
                        S[i, j] = Am[i, j] - (zz if i == j else 0)
                    for j in range(m):
                        S[i, n + j] = Bm[i, j]
                for i in range(m):
                    for j in range(n):
                        S[n + i, j] = Cm[i, j]
                try:
                    Si = mp.inverse(S)
                except ZeroDivisionError:   # S(z) singular at working precision
                    break
                tr = mp.fsum(Si[i, i] for i in range(n))
                dz = 1 / tr
                zz = zz + dz
                if abs(dz) < mp.mpf(10) ** (-(ZERO_DPS - 3)) * max(1, abs(zz)):
                    break
            else:
                raise RuntimeError("Newton did not converge")
            refined.append(zz)
        # cross-check: zero dynamics on ker C
        P = mp.eye(n) - Bm * mp.inverse(Cm * Bm) * Cm
        Q, _ = mp.qr(Cm.T, mode="full")
        Q2 = Q[:, m:n]
        ev = mp.eig(Q2.T * P * Am * Q2, left=False, right=False)
        diff = 0
        for z in refined:
            diff = max(diff, min(abs(z - e) for e in ev) / max(1, abs(z)))
        note_check("zeros_newton_vs_zero_dynamics_rel", diff)
        # distinct roots (Newton converged to n - m different zeros)
        for i in range(len(refined)):
            for j in range(i + 1, len(refined)):
                assert abs(refined[i] - refined[j]) > 1e-8 * max(1, abs(refined[i]))
        return clean_conj(refined, n - m)


def quantize(M):
    return np.round(np.asarray(M) / QUANT) * QUANT


def exact_matmul_check(F, M):
    """Assert that F @ M in floating point is exact (compare with Fractions)."""
    got = F @ M
    for i in range(F.shape[0]):
        for j in range(M.shape[1]):
            ex = sum(Fraction(float(F[i, k])) * Fraction(float(M[k, j]))
                     for k in range(F.shape[1]))
            assert Fraction(float(got[i, j])) == ex, (i, j)
    return got


def zeros_record(name, A, B, C, D, zeros, case, extra=None):
    rec = {"name": name, "case": case}
    rec.update(sys_fields(A, B, C, D))
    rec["zeros"] = zeros
    worst = 0.0
    for z in zeros:
        worst = max(worst, zero_check(A, B, C, D, complex(z[0], z[1])))
    rec["check_sigma_min_rel"] = worst
    note_check("zeros_sigma_min_rel_max", worst)
    if extra:
        rec.update(extra)
    return rec


def generic_no_zero_check(A, B, C, D, seed):
    """Finite zeros of G are among those of the square W G (tall) / G W (wide)."""
    rng = np.random.default_rng(seed + 50000)
    p, m = D.shape
    if p > m:
        W = rng.standard_normal((m, p))
        As, Bs, Cs, Ds = A, B, W @ C, W @ D
    else:
        W = rng.standard_normal((m, p))
        As, Bs, Cs, Ds = A, B @ W, C, D @ W
    k = Ds.shape[0]
    n = A.shape[0]
    L = np.block([[As, Bs], [Cs, Ds]])
    M = sla.block_diag(np.eye(n), np.zeros((k, k)))
    w = sla.eig(L, M, right=False, homogeneous_eigvals=True)
    finite = np.abs(w[1]) > 1e-9 * np.abs(w[0])
    cands = w[0][finite] / w[1][finite]
    ratios = [zero_check(A, B, C, D, z) for z in cands]
    return (min(ratios) if ratios else float("inf")), int(cands.size)


def section_zeros():
    out = []
    base = {}
    # (a) square, D invertible
    table_a = [(2, 1), (3, 1), (4, 2), (5, 2), (6, 3), (8, 3), (7, 2), (3, 3)]
    for k, (n, m) in enumerate(table_a):
        A, B, C, _, seed, rej = draw_rss(201 + k, n, m, m, False)
        rng = np.random.default_rng(seed)
        while True:
            D = quantize(rng.standard_normal((m, m)))
            if np.linalg.cond(D) < 100:
                break
        C = quantize(C)
        zs = zeros_d_invertible(A, B, C, D)
        name = "zeros_a_s%d_n%d_m%d" % (seed, n, m)
        ex = {"seed": seed, "method": "eig(A - B D^-1 C), mpmath %d digits" % ZERO_DPS}
        if rej:
            ex["rejected_seeds"] = rej
        out.append(zeros_record(name, A, B, C, D, zs, "a", ex))
        base[name] = (A, B, C, D, zs, seed)
    # (b) square strictly proper, C B invertible
    table_b = [(3, 1), (5, 1), (4, 2), (6, 2), (5, 3), (8, 3)]
    for k, (n, m) in enumerate(table_b):
        def chk(A, B, C, D):
            Cq = quantize(C)
            if np.linalg.cond(Cq @ B) > 1e4:
                return "cond(C B) = %.3g > 1e4" % np.linalg.cond(Cq @ B)
            return None
        A, B, C, D, seed, rej = draw_rss(301 + k, n, m, m, False, extra_check=chk)
        C = quantize(C)
        zs = zeros_strictly_proper(A, B, C)
        name = "zeros_b_s%d_n%d_m%d" % (seed, n, m)
        ex = {"seed": seed, "method": ("scipy QZ of the Rosenbrock pencil (finite "
                                       "eigenvalues), Newton-polished on det S(z) in "
                                       "mpmath %d digits" % ZERO_DPS)}
        if rej:
            ex["rejected_seeds"] = rej
        out.append(zeros_record(name, A, B, C, D, zs, "b", ex))
        base[name] = (A, B, C, D, zs, seed)
    # (c) tall [G; F G] and (d) wide duals
    names = list(base)
    tall_src = [names[2], names[3], names[5], names[10], names[11], names[13]]  # p >= 2
    tall = []
    for k, src in enumerate(tall_src):
        A, B, C, D, zs, seed = base[src]
        p = C.shape[0]
        kk = 1 + k % 2
        rng = np.random.default_rng(400 + k)
        F = rng.integers(-3, 4, size=(kk, p)).astype(float)
        while not np.any(F != 0, axis=1).all():
            F = rng.integers(-3, 4, size=(kk, p)).astype(float)
        Ct = np.vstack([C, exact_matmul_check(F, C)])
        Dt = np.vstack([D, exact_matmul_check(F, D)])
        name = "zeros_c_tall_%d_from_%s" % (k, src)
        ex = {"source": src, "F": mat(F), "seed": 400 + k,
              "method": "zeros of the source system (extra outputs F C, F D exact)"}
        out.append(zeros_record(name, A, B, Ct, Dt, zs, "c", ex))
        tall.append((name, A, B, Ct, Dt, zs))
    for k in range(4):
        src, A, B, Ct, Dt, zs = tall[k]
        name = "zeros_d_wide_%d_dual_of_%s" % (k, src.split("_from_")[0])
        ex = {"source": src, "method": "dual (A^T, C^T, B^T, D^T) of the tall system"}
        out.append(zeros_record(name, A.T.copy(), Ct.T.copy(), B.T.copy(), Dt.T.copy(),
                                zs, "d", ex))
    # (e) generic non-square, no finite zeros
    table_e = [(4, 2, 1, True), (5, 1, 2, False), (6, 3, 2, True)]
    for k, (n, p, m, wd) in enumerate(table_e):
        A, B, C, D, seed, rej = draw_rss(501 + k, n, p, m, False)
        if wd:
            D = np.random.default_rng(seed).standard_normal((p, m))
        ratio, ncand = generic_no_zero_check(A, B, C, D, seed)
        assert ratio > 1e-6, ratio
        note_check("zeros_generic_min_sigma_rel_at_candidates", ratio, min)
        name = "zeros_e_generic_s%d_n%d_p%d_m%d" % (seed, n, p, m)
        ex = {"seed": seed, "check_no_zero_min_sigma_rel": ratio,
              "method": ("generic p != m: no finite zeros; verified: the %d finite zeros "
                         "of the squared-down system (W G for tall, G W for wide, random "
                         "W) all give sigma_min(S(z))/sigma_max(S(z)) >= %.3g for G"
                         % (ncand, ratio))}
        if rej:
            ex["rejected_seeds"] = rej
        rec = zeros_record(name, A, B, C, D, [], "e", ex)
        out.append(rec)
    # (f) SISO from transfer functions, controllable canonical form
    s_cases = []
    # num (s-1)(s+2)(s^2+s+4), den (s+1)(s+3)(s+5)(s^2+2s+10)
    num1 = np.polymul(np.polymul([1, -1], [1, 2]), [1, 1, 4])
    den1 = np.polymul(np.polymul(np.polymul([1, 1], [1, 3]), [1, 5]), [1, 2, 10])
    z1 = [complex(1, 0), complex(-2, 0), complex(-0.5, math.sqrt(15) / 2),
          complex(-0.5, -math.sqrt(15) / 2)]
    s_cases.append(("zeros_f_siso_strictly_proper", num1, den1, z1,
                    "(s-1)(s+2)(s^2+s+4) / ((s+1)(s+3)(s+5)(s^2+2s+10))"))
    # biproper: num 2(s+0.5)(s-3)(s^2-2s+10)(s+4), den (s+1)(s+6)(s^2+0.5s+9)(s+3)
    num2 = 2 * np.polymul(np.polymul(np.polymul([1, 0.5], [1, -3]), [1, -2, 10]), [1, 4])
    den2 = np.polymul(np.polymul(np.polymul([1, 1], [1, 6]), [1, 0.5, 9]), [1, 3])
    z2 = [complex(-0.5, 0), complex(3, 0), complex(1, 3), complex(1, -3), complex(-4, 0)]
    s_cases.append(("zeros_f_siso_biproper", num2, den2, z2,
                    "2(s+0.5)(s-3)(s^2-2s+10)(s+4) / ((s+1)(s+6)(s^2+0.5s+9)(s+3))"))
    for name, num, den, zs, desc in s_cases:
        den = np.asarray(den, float)
        num = np.asarray(num, float)
        assert den[0] == 1 and num.size == den.size - (1 if "strictly" in name else 0)
        nd = den.size - 1
        num = np.concatenate([np.zeros(nd + 1 - num.size), num])
        d = num[0]
        b = num[1:] - d * den[1:]              # strictly proper remainder, descending
        A = np.zeros((nd, nd))
        A[:-1, 1:] = np.eye(nd - 1)
        A[-1, :] = -den[1:][::-1]              # last row: -a0, -a1, ..., -a_{n-1}
        B = np.zeros((nd, 1))
        B[-1, 0] = 1.0
        C = b[::-1].reshape(1, nd)             # b0, b1, ..., b_{n-1}
        D = np.array([[d]])
        # check the realization against the TF exactly at a test point
        s0 = 0.3 + 0.7j
        g_ss = (C @ np.linalg.solve(s0 * np.eye(nd) - A, B) + D)[0, 0]
        g_tf = np.polyval(num, s0) / np.polyval(den, s0)
        assert abs(g_ss - g_tf) < 1e-12 * abs(g_tf)
        ex = {"tf": desc, "num": [float(v) for v in num], "den": [float(v) for v in den],
              "method": ("chosen zeros; controllable canonical form (A companion, last "
                         "row -a0..-a_{n-1}, B = e_n, C = b0..b_{n-1}, D = leading num "
                         "coefficient), all coefficients exact in binary")}
        out.append(zeros_record(name, A, B, C, D, roots_list(zs), "f", ex))
    return out


# ---------------------------------------------------------------------------
# damp
# ---------------------------------------------------------------------------

def damp_systems():
    cont = []
    cont.append(("integrator_plus_real", np.array([[0.0, 1.0], [0.0, -2.0]])))
    cont.append(("real_poles", np.array([[-1.0, 2.0, 0.5], [0.0, -3.0, 1.0],
                                         [0.0, 0.0, -10.0]])))
    cont.append(("complex_pair", np.array([[-0.5, 2.0], [-2.0, -0.5]])))
    np.random.seed(801)
    cont.append(("rss_dense_s801_n5", np.array(ct.rss(5, 1, 1).A)))
    cont.append(("unstable_mixed", np.array([[0.5, 1.0, 0.0, 0.0],
                                             [0.0, 0.2, 2.0, 0.3],
                                             [0.0, -2.0, 0.2, 0.0],
                                             [0.0, 0.0, 0.0, -1.0]])))
    cont.append(("double_integrator_plus_real", np.array([[0.0, 1.0, 0.0],
                                                          [0.0, 0.0, 1.0],
                                                          [0.0, 0.0, -1.0]])))
    # lightly damped pair wn = 10, zeta = 0.01, plus real pole -100 (companion)
    den = np.polymul([1, 0.2, 100], [1, 100])
    Ac = np.zeros((3, 3))
    Ac[:-1, 1:] = np.eye(2)
    Ac[-1, :] = -den[1:][::-1]
    cont.append(("light_pair_companion", Ac))
    cont.append(("undamped_pair_plus_real", np.array([[0.0, 3.0, 0.0], [-3.0, 0.0, 0.0],
                                                      [0.0, 0.0, -2.0]])))
    disc = []
    disc.append(("z_equals_one", 0.1, np.array([[1.0, 0.1], [0.0, 0.5]])))
    r, th = 0.8, 0.5
    disc.append(("complex_pair_plus_real", 0.05,
                 np.array([[r * math.cos(th), -r * math.sin(th), 0.0],
                           [r * math.sin(th), r * math.cos(th), 0.2],
                           [0.0, 0.0, 0.3]])))
    disc.append(("negative_real", 0.2, np.array([[-0.5, 1.0], [0.0, 0.9]])))
    r, th = 1.05, 0.3
    disc.append(("unstable_mixed", 0.5,
                 np.array([[1.2, 0.0, 0.0],
                           [0.0, r * math.cos(th), -r * math.sin(th)],
                           [0.0, r * math.sin(th), r * math.cos(th)]])))
    np.random.seed(802)
    disc.append(("drss_dense_s802_n4", 0.25, np.array(ct.drss(4, 1, 1, dt=0.25).A)))
    disc.append(("z_equals_zero_deadbeat", 0.1, np.array([[0.0, 1.0], [0.0, 0.5]])))
    return cont, disc


def damp_record(name, A, dt):
    n = A.shape[0]
    sys_ = ct.ss(A, np.zeros((n, 1)), np.zeros((1, n)), 0, dt if dt is not None else 0)
    with warnings.catch_warnings(record=True) as wl:
        warnings.simplefilter("always")
        wn, zeta, poles = ct.damp(sys_, doprint=False)
    rec = {"name": name, "dt": dt, "A": mat(A),
           "poles": [cpair(z) for z in poles],
           "wn": [float(v) for v in wn], "zeta": [float(v) for v in zeta]}
    order = sorted(range(len(poles)), key=lambda i: (wn[i], poles[i].imag))
    rec["sorted"] = [{"pole": cpair(poles[i]), "wn": float(wn[i]), "zeta": float(zeta[i])}
                     for i in order]
    msgs = sorted({"%s: %s" % (w.category.__name__, str(w.message).strip()) for w in wl})
    if msgs:
        rec["warnings"] = msgs
    return rec


def section_damp():
    cont, disc = damp_systems()
    out = [damp_record(name, A, None) for name, A in cont]
    out += [damp_record(name, A, dt) for name, dt, A in disc]
    return out


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------

def main():
    cont, disc = build_systems()
    hinf = section_hinf(cont, disc)
    h2 = section_h2(cont, disc)
    hsv, hsv_skipped = section_hsv(cont, disc)
    zeros = section_zeros()
    damp = section_damp()

    meta = {
        "generator": "tools/gen_mimo_fixtures.py",
        "python": platform.python_version(),
        "control": ct.__version__,
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "mpmath": mpmath.__version__,
        "slycot": "not installed (no python-control function that needs it was used)",
        "conventions": ("matrices as lists of rows; complex as [re, im]; root/eigenvalue "
                        "lists sorted by (re, im) ascending, conjugate pairs exactly "
                        "conjugate, real roots im = 0.0; full-precision floats; "
                        "non-finite floats as \"inf\"/\"-inf\"/\"nan\"; dt null for "
                        "continuous"),
        "seeds": ("control.rss/drss: np.random.seed(seed) right before the call (legacy "
                  "global generator, the only one rss uses); other randomness: "
                  "np.random.default_rng(seed) per case; retries use seed + 1000; "
                  "random draws rejected if max Re(p) >= %g (continuous), max |p| >= %g "
                  "or a pole within 1e-2 of z = -1 (discrete), max|p|/min|p| > %g, "
                  "repeated poles (relative separation < %g), a zero column of B / row "
                  "of C, or (where wanted) D == 0"
                  % (MAX_REAL_POLE, MAX_DISC_RADIUS, MAX_POLE_RATIO, MIN_POLE_SEP)),
        "hinf_method": (
            "sigma_max(C (xI - A)^-1 B + D) by numpy (batched solve + SVD). Continuous: "
            "x = jw on w = logspace(log10(1e-4 min|p|), log10(1e4 max|p|), %d) plus w = 0, "
            "|Im p| and |p| of every pole; discrete (dt = %g): x = exp(jw dt) on "
            "linspace(0, pi/dt, %d) U logspace(log10(pi/dt) - 6, log10(pi/dt), %d) U "
            "|angle p|/dt. The top %d grid local maxima are refined with "
            "scipy.optimize.minimize_scalar(-sigma_max, bounds=(w[i-1], w[i+1]), "
            "method='bounded', xatol=1e-14 max(w[i], w[i+1])); hinf is the best of the "
            "refined and grid values (a result within a bracket of w = 0, or of "
            "pi/dt, whose value exceeds the end-point value by <= 1e-14 relative is "
            "snapped to that end point: the slope is zero there); continuous: if sigma_max(D) >= that, hinf = "
            "sigma_max(D) and peak_frequency = \"inf\". Hamiltonian cross-check: "
            "H(gamma) = [[A - B R^-1 D^T C, -gamma B R^-1 B^T], [gamma C^T S^-1 C, "
            "-A^T + C^T D R^-1 B^T]], R = D^T D - gamma^2 I, S = D D^T - gamma^2 I; "
            "check_above = min |Re l|/|l| over eig H(hinf (1 + 1e-8)) (should be "
            "> 1e-7: no imaginary-axis eigenvalue), check_below = same at hinf (1 - 1e-6) "
            "(~0). For discrete systems the check is applied to the bilinear image "
            "Ac = (A+I)^-1 (A-I), Bc = sqrt2 (A+I)^-1 B, Cc = sqrt2 C (A+I)^-1, "
            "Dc = D - C (A+I)^-1 B, which has the same H-inf norm "
            "(G_c(j tan(w dt/2)) = G_d(exp(jw dt)))."
            % (N_LOG_CONT, DT_DISCRETE, N_LIN_DISC, N_LOG_DISC, N_REFINE)),
        "h2_method": ("continuous (the hinf continuous systems with D := 0, names "
                      "suffixed _D0): h2 = sqrt(trace(C Wc C^T)), Wc = "
                      "scipy.linalg.solve_continuous_lyapunov(A, -B B^T); discrete "
                      "(D kept): h2 = sqrt(trace(C Wc C^T) + trace(D D^T)), Wc = "
                      "scipy.linalg.solve_discrete_lyapunov(A, B B^T). check_obs = "
                      "relative difference to sqrt(trace(B^T Wo B) (+ trace(D^T D))) with "
                      "Wo from (A^T, C^T C). h2_mp = the same formula with Wc solved in "
                      "mpmath at %d digits (Kronecker form, as for hsv), rounded to "
                      "double; check_mp = |h2 - h2_mp| / h2_mp. h2 is the scipy value "
                      "asked for; h2_mp is the more accurate one (use it for tight "
                      "tolerances)." % H2_DPS),
        "hsv_method": ("square-root method in mpmath at %d digits: Wc and Wo solved "
                       "directly in mpmath from the Kronecker (vectorised) form "
                       "(I kron A + A kron I) vec W = -vec(Q) (continuous) / "
                       "(A kron A - I) vec W = -vec(Q) (discrete) with mp.lu_solve "
                       "(no scipy start), symmetrised; Cholesky-free factors L = U "
                       "diag(sqrt(max(lambda, 0))) from mp.eigsy; hsv = mp.svd_r(Lo^T Lc) "
                       "sorted descending. check_50dps_rel = max relative difference to "
                       "the same computation at %d digits. Values below %g hsv_max at 30 "
                       "digits are reported as 0.0 (only the non-minimal system; an "
                       "exactly-zero HSV comes out ~10^(-dps/2) from rounding of the "
                       "Gramian, and is < 1e-20 at 50 digits). Random systems with "
                       "hsv_min/hsv_max < %g would be skipped (listed in hsv_skipped)."
                       % (HSV_DPS, HSV_CHECK_DPS, HSV_ZERO_REL, HSV_MIN_RATIO)),
        "hsv_skipped": hsv_skipped,
        "zeros_method": (
            "(a) square, D invertible: eig(A - B D^-1 C) with mp.eig at %d digits. "
            "(b) square, D = 0, C B invertible: scipy.linalg.eig(L, M, "
            "homogeneous_eigvals=True) of the Rosenbrock pencil L = [[A, B], [C, 0]], "
            "M = [[I, 0], [0, 0]], finite ones kept (|beta| > 1e-9 |alpha|; exactly n - m), "
            "each polished by Newton on det S(z) (z += 1/trace((S(z)^-1)[:n, :n])) in "
            "mpmath at %d digits, cross-checked against mp.eig of the zero dynamics "
            "Q2^T (I - B (CB)^-1 C) A Q2 (Q2 = basis of ker C). C and D of the (a)/(b) "
            "systems are quantised to multiples of 2^-12 so that (c) C_tall = [C; F C], "
            "D_tall = [D; F D] with integer F (entries -3..3) are exact in floating "
            "point (checked with fractions) and the tall/wide systems have exactly the "
            "zeros of G. (d) wide = (A^T, C_tall^T, B^T, D_tall^T). (e) generic p != m, "
            "no finite zeros (empty list). (f) SISO controllable canonical form from a "
            "transfer function with chosen zeros. check_sigma_min_rel = max over the "
            "reference zeros of sigma_min(S(z)) / sigma_max(S(z)), S(z) = [[A - zI, B], "
            "[C, D]], numpy SVD in double."
            % (ZERO_DPS, ZERO_DPS)),
        "damp_method": ("control.damp(sys, doprint=False) with sys = control.ss(A, 0, 0, 0, "
                        "dt); python-control 0.10.2 returns (wn, zeta, poles) in that "
                        "order, poles = numpy.linalg.eigvals(A) order (stored as is in "
                        "poles/wn/zeta) and 'sorted' = the same triples sorted by (wn, "
                        "pole imag) ascending. Discrete poles are mapped by s = log(z)/dt "
                        "(principal branch), wn = |s|, zeta = -Re(s)/wn."),
        "damp_edge_cases": ("a pole exactly at s = 0 gives wn = 0, zeta = nan (0/0, numpy "
                            "RuntimeWarning 'invalid value encountered in divide'); a pole "
                            "exactly at z = 1 likewise gives wn = 0, zeta = nan; a pole "
                            "exactly at z = 0 gives wn = inf, zeta = nan (log(0) = -inf); "
                            "a negative real z pole maps to s = (ln|z| + j pi)/dt."),
        "checks": None,
    }
    meta["checks"] = dict(sorted(CHECKS.items()))

    dumps = lambda o: json.dumps(sanitize(o), allow_nan=False, separators=(",", ":"))
    parts = []
    for key, recs in (("hinf", hinf), ("h2", h2), ("hsv", hsv), ("zeros", zeros),
                      ("damp", damp)):
        parts.append('"%s":[\n' % key + ",\n".join(dumps(r) for r in recs) + "\n]")
    text = ('{"meta":' + json.dumps(sanitize(meta), allow_nan=False, indent=1) + ",\n" +
            ",\n".join(parts) + "}\n")
    json.loads(text)
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as fh:
        fh.write(text)

    print("wrote %s (%d bytes)" % (OUT, len(text.encode())))
    print("counts: hinf %d (continuous %d, discrete %d), h2 %d, hsv %d, zeros %d, damp %d"
          % (len(hinf), len(cont), len(disc), len(h2), len(hsv), len(zeros), len(damp)))
    for r in hinf:
        print("  hinf %-28s %.12g at w=%s  above %.2e below %.2e"
              % (r["name"], r["hinf"], r["peak_frequency"], r["check_above"],
                 r["check_below"]))
    cases = {}
    for r in zeros:
        cases[r["case"]] = cases.get(r["case"], 0) + 1
    print("zeros per case:", cases)
    for r in damp:
        print("  damp %-28s zeta %s" % (r["name"], r["zeta"]))
    print("hsv skipped:", hsv_skipped)
    print("checks:")
    for k, v in sorted(CHECKS.items()):
        print("  %-45s %.3e" % (k, v))
    return 0


if __name__ == "__main__":
    sys.exit(main())
