"""Generate scipy / python-control reference fixtures for kendali's state-space design.

What it generates
-----------------
``tests/fixtures/design.json`` (path relative to the repository root), an object with:

* ``meta``      -- library versions, seeds, the equation each section solves, residual and
  condition-estimate formulas, and numerically checked convention findings.
* ``care``      -- 42 seeded random continuous algebraic Riccati problems (every (n, m) with
  n = 1..12, m = 1..3, plus 6 extras incl. n=12 m=3), 14 with a cross term N;
  X from ``scipy.linalg.solve_continuous_are``, K, closed-loop eigenvalues, relative
  residual, Kenney-Hewer style condition estimate, ``well_conditioned``.
* ``dare``      -- 24 discrete Riccati problems (spectral radius 0.3..1.5, 4 singular A,
  8 with N); X from ``scipy.linalg.solve_discrete_are``, same extra fields.
* ``lyap``      -- 20 stable + 5 unstable (but solvable) A X + X A^T + Q = 0.
* ``dlyap``     -- 16 Schur-stable + 4 unstable (but solvable) A X A^T - X + Q = 0.
* ``sylvester`` -- 15 A X + X B = C with rectangular C.
* ``gram``      -- 15 continuous (``control.rss``) and 10 discrete (``control.drss``, dt=0.1)
  stable systems with controllability / observability Gramians.
* ``lqr`` / ``dlqr`` -- ``control.lqr`` / ``control.dlqr`` (K, S, E) on 10 problems each.
* ``lqe`` / ``dlqe`` -- ``control.lqe`` / ``control.dlqe`` (L, P, E) on 10 problems each, plus
  3 each with a noise cross-covariance NN computed with scipy (python-control 0.10.2 raises
  ControlNotImplemented for NN); dlqe records also hold M_innovation, L_predictor, Z_posterior.
* ``place``     -- 25 pole-placement problems: ``scipy.signal.place_poles`` (method "YT")
  gain and achieved poles, and ``control.acker`` for single-input n <= 8.

Conventions: matrices as lists of rows (row-major); complex numbers as [re, im];
eigenvalue / pole lists sorted by (re, im) ascending; floats with full (round-trip)
precision; non-finite floats as "inf" / "-inf" / "nan" (none occur).  Gains are for
u = -K x (so closed loop A - B K) and estimators use A - L C.  The equations solved by each
section are written out in meta["equations"].

Randomness: each case draws from ``np.random.default_rng(seed)`` with its own seed (stored
per record); ``control.rss`` / ``control.drss`` use the global generator, seeded with
``np.random.seed(seed)`` immediately before the call.  A draw that fails an acceptance
check is redrawn with seed + 100000 and the rejected seeds are listed in the record.

python-control 0.10.2 without slycot (the reference environment has none) uses its scipy
code paths: lqr/dlqr/lqe/dlqe call scipy's solve_continuous_are / solve_discrete_are.
``control.gram`` needs slycot (sb03md) and is therefore unavailable; the Gramians are
computed with ``control.lyap`` / ``control.dlyap`` (method="scipy") and cross-checked
against scipy.linalg and a dense Kronecker-product solve (see meta["gram_check"]).

How to run (from the repository root)
-------------------------------------
    OPENBLAS_NUM_THREADS=1 python tools/gen_design_fixtures.py

(create the environment with ``bash tools/reference-env.sh`` (see ``tools/README.md``) if missing; the
script sets OPENBLAS_NUM_THREADS=1 itself before importing numpy).  Output is deterministic.

Versions used to produce the committed fixture
----------------------------------------------
python-control 0.10.2, scipy 1.17.1, numpy 2.4.6, sympy 1.14.0 (also recorded in meta).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.linalg as sla  # noqa: E402
import scipy.signal as ssig  # noqa: E402
from scipy.optimize import linear_sum_assignment  # noqa: E402
import sympy as sp  # noqa: E402

import control as ct  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "tests", "fixtures", "design.json")

COND_LIMIT = 1e8
RESID_LIMIT = 1e-12
RESEED = 100000


# ---------------------------------------------------------------------------
# Serialisation helpers (same conventions as tools/gen_lti_fixtures.py)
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
    M = np.asarray(M)
    assert not np.iscomplexobj(M) or np.all(M.imag == 0), "complex matrix"
    return [[float(v) for v in row] for row in np.atleast_2d(np.real(M).astype(float))]


def eigs_list(r):
    r = np.atleast_1d(np.asarray(r, dtype=complex))
    return [[float(z.real), float(z.imag)]
            for z in sorted(r, key=lambda z: (z.real, z.imag))]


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


def tidy(rec):
    if not rec.get("warnings"):
        rec.pop("warnings", None)
    return rec


def fro(M):
    return float(np.linalg.norm(M, "fro"))


def n2(M):
    return float(np.linalg.norm(np.atleast_2d(M), 2))


def sym(M):
    M = np.asarray(M, dtype=float)
    return (M + M.T) / 2


def rel_diff(X, Y):
    return fro(X - Y) / max(fro(Y), 1e-300)


# ---------------------------------------------------------------------------
# Random building blocks (all take an np.random.Generator)
# ---------------------------------------------------------------------------

def rand_orth(rng, n):
    q, r = np.linalg.qr(rng.standard_normal((n, n)))
    return q * np.sign(np.diag(r))


def rand_spd(rng, m, ill=False):
    """Random SPD m x m; ill=True gives eigenvalues logspace(-3, 3) (or 1e-3/1e3 for m=1)."""
    if ill:
        ev = np.logspace(-3, 3, m) if m > 1 else np.array([rng.choice([1e-3, 1e3])])
    else:
        ev = rng.uniform(0.5, 2.0, m)
    U = rand_orth(rng, m)
    return sym(U @ np.diag(ev) @ U.T)


def rand_a(rng, n, kind):
    """Random A: 'mixed' = randn/sqrt(n); 'stable'/'unstable' shifted copies."""
    A = rng.standard_normal((n, n)) / math.sqrt(n)
    ev = np.linalg.eigvals(A)
    if kind == "stable":
        A -= (np.max(ev.real) + rng.uniform(0.1, 1.0)) * np.eye(n)
    elif kind == "unstable":
        A += (rng.uniform(0.1, 1.0) - np.max(ev.real)) * np.eye(n)
    elif kind == "scaled":     # poorly scaled state coordinates
        D = np.diag(np.logspace(-1, 1, n)) if n > 1 else np.eye(1)
        A = D @ A @ np.linalg.inv(D)
    return A


def rand_q(rng, n, kind):
    if kind == "CtC+epsI":
        C = rng.standard_normal((max(1, n // 2), n))
        return sym(C.T @ C + 1e-3 * np.eye(n))
    if kind == "rank_deficient":
        C = rng.standard_normal((max(1, (n + 1) // 3), n))
        return sym(C.T @ C)
    return rand_spd(rng, n)       # "random_spd"


def with_radius(A, rho):
    r = np.max(np.abs(np.linalg.eigvals(A)))
    return A * (rho / r) if r > 0 else A


def weights_with_cross(rng, n, m, ill_r):
    """[[Q, N], [N^T, R]] = W^T W (PSD) with R SPD; optionally scale the input block."""
    W = rng.standard_normal((n + m + 1, n + m))
    d = np.ones(n + m)
    if ill_r:
        d[n:] = np.sqrt(np.logspace(-3, 3, m)) if m > 1 else math.sqrt(rng.choice([1e-3, 1e3]))
    M = np.diag(d) @ W.T @ W @ np.diag(d)
    M = sym(M)
    return sym(M[:n, :n]), M[:n, n:].copy(), sym(M[n:, n:])


# ---------------------------------------------------------------------------
# Riccati helpers
# ---------------------------------------------------------------------------

def care_parts(A, B, Q, R, N, X):
    Nn = np.zeros(B.shape) if N is None else N
    K = np.linalg.solve(R, B.T @ X + Nn.T)
    T = (X @ B + Nn) @ np.linalg.solve(R, B.T @ X + Nn.T)
    res = A.T @ X + X @ A - T + Q
    den = fro(A.T @ X) + fro(X @ A) + fro(Q) + fro(T)
    return K, fro(res) / den


def care_cond(A, B, Q, R, N, X, K):
    Ac = A - B @ K
    if N is not None:   # equivalent N-free problem
        A = A - B @ np.linalg.solve(R, N.T)
        Q = Q - N @ np.linalg.solve(R, N.T)
    G = B @ np.linalg.solve(R, B.T)
    H = sla.solve_continuous_lyapunov(Ac.T, -np.eye(A.shape[0]))
    nx = n2(X) or 1.0
    return (n2(Q) + 2 * n2(A) * nx + n2(G) * nx ** 2) * n2(H) / nx


def dare_parts(A, B, Q, R, N, X):
    Nn = np.zeros(B.shape) if N is None else N
    S = R + B.T @ X @ B
    K = np.linalg.solve(S, B.T @ X @ A + Nn.T)
    T = (A.T @ X @ B + Nn) @ np.linalg.solve(S, B.T @ X @ A + Nn.T)
    res = A.T @ X @ A - X - T + Q
    den = fro(A.T @ X @ A) + fro(X) + fro(T) + fro(Q)
    return K, fro(res) / den


def dare_cond(A, B, Q, R, N, X, K):
    Ac = A - B @ K
    if N is not None:
        A = A - B @ np.linalg.solve(R, N.T)
        Q = Q - N @ np.linalg.solve(R, N.T)
    G = B @ np.linalg.solve(R, B.T)
    H = sla.solve_discrete_lyapunov(Ac.T, np.eye(A.shape[0]))   # Ac^T H Ac - H + I = 0
    nx = n2(X) or 1.0
    return (n2(Q) + n2(A) ** 2 * nx * (1 + n2(G) * nx)) * n2(H) / nx


def lyap_resid(A, Q, X):
    return fro(A @ X + X @ A.T + Q) / (fro(A @ X) + fro(X @ A.T) + fro(Q))


def dlyap_resid(A, Q, X):
    return fro(A @ X @ A.T - X + Q) / (fro(A @ X @ A.T) + fro(X) + fro(Q))


# ---------------------------------------------------------------------------
# care / dare
# ---------------------------------------------------------------------------

A_KINDS = ["mixed", "stable", "unstable", "scaled"]
Q_KINDS = ["CtC+epsI", "rank_deficient", "random_spd"]


def care_section():
    sizes = [(n, m) for n in range(1, 13) for m in range(1, 4)]
    sizes += [(12, 3), (12, 3), (10, 2), (8, 3), (6, 1), (12, 1)]
    out = []
    for k, (n, m) in enumerate(sizes):
        rejected = []
        attempt = 0
        while True:
            seed = 1000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            a_kind = A_KINDS[k % 4]
            q_kind = Q_KINDS[(k // 4) % 3]
            ill_r = (k % 5 == 3)
            cross = (k % 3 == 1)
            A = rand_a(rng, n, a_kind)
            B = rng.standard_normal((n, m))
            if cross:
                Q, N, R = weights_with_cross(rng, n, m, ill_r)
                q_kind = "W^T W split"
            else:
                Q, N, R = rand_q(rng, n, q_kind), None, rand_spd(rng, m, ill_r)
            rec = {"name": "care_%d_n%d_m%d" % (k, n, m), "seed": seed, "n": n, "m": m,
                   "A_kind": a_kind, "Q_kind": q_kind, "R_ill_scaled": ill_r}
            try:
                X = capture(rec, sla.solve_continuous_are, A, B, Q, R, s=N)
            except (np.linalg.LinAlgError, ValueError) as e:
                rejected.append({"seed": seed, "reason": "%s: %s" % (type(e).__name__, e)})
                continue
            K, res = care_parts(A, B, Q, R, N, X)
            ev = np.linalg.eigvals(A - B @ K)
            if np.max(ev.real) >= -1e-8:
                rejected.append({"seed": seed, "reason": "closed loop not stable"})
                continue
            break
        cond = care_cond(A, B, Q, R, N, X, K)
        rec.update(A=mat(A), B=mat(B), Q=mat(Q), R=mat(R), N=None if N is None else mat(N),
                   X=mat(X), K=mat(K), closed_loop_eigs=eigs_list(ev), residual=res,
                   cond=cond, well_conditioned=bool(cond < COND_LIMIT and res < RESID_LIMIT))
        if rejected:
            rec["rejected_seeds"] = rejected
        rec["_np"] = (A, B, Q, R, N, X)
        out.append(tidy(rec))
    return out


def dare_section():
    sizes = [(n, (n + j) % 3 + 1) for j in (0, 1) for n in range(1, 13)]
    sizes[-1] = (12, 3)
    sizes[-2] = (12, 2)
    rhos = np.linspace(0.3, 1.5, len(sizes))
    perm = np.random.default_rng(7).permutation(len(sizes))
    singular = {3: "zero_column", 8: "rank_deficient", 12: "zero_matrix_n1",
                19: "rank_deficient"}
    sizes[12] = (1, 1)
    out = []
    for k, (n, m) in enumerate(sizes):
        rejected = []
        attempt = 0
        while True:
            seed = 2000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            rho = float(rhos[perm[k]])
            A = with_radius(rng.standard_normal((n, n)), rho)
            a_kind = "random, spectral radius %.3f" % rho
            if k in singular:
                s = singular[k]
                if s == "zero_column":
                    A[:, rng.integers(n)] = 0.0
                elif s == "rank_deficient":
                    U, sv, Vt = np.linalg.svd(A)
                    sv[n // 2:] = 0.0
                    A = with_radius(U @ np.diag(sv) @ Vt, rho)
                else:
                    A = np.zeros((n, n))
                a_kind = "singular (%s), spectral radius %.3f" % (s, np.max(np.abs(np.linalg.eigvals(A))))
            B = rng.standard_normal((n, m))
            ill_r = (k % 5 == 2)
            cross = (k % 3 == 2)
            if cross:
                Q, N, R = weights_with_cross(rng, n, m, ill_r)
                q_kind = "W^T W split"
            else:
                q_kind = Q_KINDS[k % 3]
                Q, N, R = rand_q(rng, n, q_kind), None, rand_spd(rng, m, ill_r)
            rec = {"name": "dare_%d_n%d_m%d" % (k, n, m), "seed": seed, "n": n, "m": m,
                   "A_kind": a_kind, "singular_A": k in singular, "Q_kind": q_kind,
                   "R_ill_scaled": ill_r}
            try:
                X = capture(rec, sla.solve_discrete_are, A, B, Q, R, s=N)
            except (np.linalg.LinAlgError, ValueError) as e:
                rejected.append({"seed": seed, "reason": "%s: %s" % (type(e).__name__, e)})
                continue
            K, res = dare_parts(A, B, Q, R, N, X)
            ev = np.linalg.eigvals(A - B @ K)
            if np.max(np.abs(ev)) >= 1 - 1e-8:
                rejected.append({"seed": seed, "reason": "closed loop not Schur stable"})
                continue
            break
        cond = dare_cond(A, B, Q, R, N, X, K)
        rec.update(A=mat(A), B=mat(B), Q=mat(Q), R=mat(R), N=None if N is None else mat(N),
                   X=mat(X), K=mat(K), closed_loop_eigs=eigs_list(ev), residual=res,
                   cond=cond, well_conditioned=bool(cond < COND_LIMIT and res < RESID_LIMIT))
        if rejected:
            rec["rejected_seeds"] = rejected
        rec["_np"] = (A, B, Q, R, N, X)
        out.append(tidy(rec))
    return out


# ---------------------------------------------------------------------------
# lyap / dlyap / sylvester
# ---------------------------------------------------------------------------

def rand_sym_q(rng, n, psd):
    if psd:
        C = rng.standard_normal((rng.integers(1, n + 1), n))
        return sym(C.T @ C)
    S = rng.standard_normal((n, n))
    return sym(S + S.T)


def lyap_section():
    out = []
    for k in range(25):
        stable = k < 20
        n = k % 12 + 1 if stable else [3, 5, 7, 9, 12][k - 20]
        rejected = []
        attempt = 0
        while True:
            seed = 3000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            if stable:
                A = rand_a(rng, n, "stable")
            else:
                A = rng.standard_normal((n, n)) / math.sqrt(n) + 0.3 * np.eye(n)
            ev = np.linalg.eigvals(A)
            sep = float(np.min(np.abs(ev[:, None] + ev[None, :])))
            if stable and np.max(ev.real) >= 0:
                rejected.append({"seed": seed, "reason": "not stable"})
                continue
            if not stable and (np.max(ev.real) <= 0 or sep < 0.05):
                rejected.append({"seed": seed, "reason": "stable, or min|li+lj| = %.3g < 0.05" % sep})
                continue
            break
        psd = (k % 2 == 0)
        Q = rand_sym_q(rng, n, psd)
        rec = {"name": "lyap_%d_n%d" % (k, n), "seed": seed, "n": n, "stable": stable,
               "Q_psd": psd, "min_abs_eig_sum": sep}
        X = capture(rec, sla.solve_continuous_lyapunov, A, -Q)
        rec.update(A=mat(A), Q=mat(Q), X=mat(X), residual=lyap_resid(A, Q, X))
        if rejected:
            rec["rejected_seeds"] = rejected
        out.append(tidy(rec))
    return out


def dlyap_section():
    out = []
    for k in range(20):
        stable = k < 16
        n = k % 12 + 1 if stable else [2, 4, 7, 10][k - 16]
        rejected = []
        attempt = 0
        while True:
            seed = 4000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            rho = rng.uniform(0.2, 0.95) if stable else rng.uniform(1.1, 1.4)
            A = with_radius(rng.standard_normal((n, n)), rho)
            ev = np.linalg.eigvals(A)
            sep = float(np.min(np.abs(1 - ev[:, None] * ev[None, :])))
            if sep < 0.05:
                rejected.append({"seed": seed, "reason": "min|1 - li lj| = %.3g < 0.05" % sep})
                continue
            break
        psd = (k % 2 == 0)
        Q = rand_sym_q(rng, n, psd)
        rec = {"name": "dlyap_%d_n%d" % (k, n), "seed": seed, "n": n, "stable": stable,
               "spectral_radius": float(np.max(np.abs(ev))), "Q_psd": psd,
               "min_abs_one_minus_eig_products": sep}
        X = capture(rec, sla.solve_discrete_lyapunov, A, Q)
        rec.update(A=mat(A), Q=mat(Q), X=mat(X), residual=dlyap_resid(A, Q, X))
        if rejected:
            rec["rejected_seeds"] = rejected
        out.append(tidy(rec))
    return out


def sylvester_section():
    out = []
    dims = [(1, 1), (1, 3), (3, 1), (2, 2), (2, 5), (5, 2), (4, 4), (6, 3), (3, 6), (7, 7),
            (8, 5), (5, 9), (10, 1), (1, 10), (10, 10)]
    for k, (n, m) in enumerate(dims):
        rejected = []
        attempt = 0
        while True:
            seed = 5000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            A = rng.standard_normal((n, n)) / math.sqrt(n) + rng.uniform(-1, 1) * np.eye(n)
            B = rng.standard_normal((m, m)) / math.sqrt(m) + rng.uniform(-1, 1) * np.eye(m)
            ea, eb = np.linalg.eigvals(A), np.linalg.eigvals(B)
            sep = float(np.min(np.abs(ea[:, None] + eb[None, :])))
            if sep < 0.05:
                rejected.append({"seed": seed, "reason": "min|la + mu| = %.3g < 0.05" % sep})
                continue
            break
        C = rng.standard_normal((n, m))
        rec = {"name": "sylv_%d_n%d_m%d" % (k, n, m), "seed": seed, "n": n, "m": m,
               "min_abs_eig_sum": sep}
        X = capture(rec, sla.solve_sylvester, A, B, C)
        res = fro(A @ X + X @ B - C) / (fro(A @ X) + fro(X @ B) + fro(C))
        rec.update(A=mat(A), B=mat(B), C=mat(C), X=mat(X), residual=res)
        if rejected:
            rec["rejected_seeds"] = rejected
        out.append(tidy(rec))
    return out


# ---------------------------------------------------------------------------
# Gramians
# ---------------------------------------------------------------------------

def kron_lyap(A, Q, discrete):
    """Dense Kronecker solve (row-major vec): A X + X A^T + Q = 0 or A X A^T - X + Q = 0."""
    n = A.shape[0]
    I = np.eye(n)
    if discrete:
        M = np.kron(A, A) - np.eye(n * n)
    else:
        M = np.kron(A, I) + np.kron(I, A)
    return np.linalg.solve(M, -Q.reshape(-1)).reshape(n, n)


def gram_section():
    out = []
    gram_errors = set()
    worst = {"control_vs_scipy": 0.0, "control_vs_kron": 0.0}
    specs = [(k % 10 + 1, k % 3 + 1, (k // 3) % 3 + 1, None) for k in range(15)]
    specs += [(k % 10 + 1, (k + 1) % 3 + 1, k % 3 + 1, 0.1) for k in range(10)]
    specs[14] = (10, 3, 3, None)
    specs[24] = (10, 3, 3, 0.1)
    for k, (n, p, m, dt) in enumerate(specs):
        rejected = []
        attempt = 0
        while True:
            seed = 6000 + k + RESEED * attempt
            attempt += 1
            np.random.seed(seed)
            s = ct.rss(n, p, m) if dt is None else ct.drss(n, p, m, dt=dt)
            poles = s.poles()
            if dt is None and np.max(poles.real) >= -1e-2:
                rejected.append({"seed": seed, "reason": "max Re(p) = %.3g >= -1e-2" % np.max(poles.real)})
                continue
            if dt is not None and np.max(np.abs(poles)) >= 0.99:
                rejected.append({"seed": seed, "reason": "max|p| = %.4f >= 0.99" % np.max(np.abs(poles))})
                continue
            break
        A, B, C, D = (np.asarray(M, dtype=float) for M in (s.A, s.B, s.C, s.D))
        rec = {"name": "%s_%d_n%d_p%d_m%d" % ("rss" if dt is None else "drss", k, n, p, m),
               "seed": seed, "n": n, "outputs": p, "inputs": m, "dt": dt}
        for t in ("c", "o"):
            try:
                ct.gram(s, t)
            except Exception as e:  # slycot missing
                gram_errors.add("%s: %s" % (type(e).__name__, e))
        BB, CC = B @ B.T, C.T @ C
        if dt is None:
            Wc = capture(rec, ct.lyap, A, BB, method="scipy")
            Wo = capture(rec, ct.lyap, A.T, CC, method="scipy")
            sc = sla.solve_continuous_lyapunov(A, -BB), sla.solve_continuous_lyapunov(A.T, -CC)
            rc, ro = lyap_resid(A, BB, Wc), lyap_resid(A.T, CC, Wo)
        else:
            Wc = capture(rec, ct.dlyap, A, BB, method="scipy")
            Wo = capture(rec, ct.dlyap, A.T, CC, method="scipy")
            sc = sla.solve_discrete_lyapunov(A, BB), sla.solve_discrete_lyapunov(A.T, CC)
            rc, ro = dlyap_resid(A, BB, Wc), dlyap_resid(A.T, CC, Wo)
        kr = kron_lyap(A, BB, dt is not None), kron_lyap(A.T, CC, dt is not None)
        worst["control_vs_scipy"] = max(worst["control_vs_scipy"], rel_diff(Wc, sc[0]), rel_diff(Wo, sc[1]))
        worst["control_vs_kron"] = max(worst["control_vs_kron"], rel_diff(Wc, kr[0]), rel_diff(Wo, kr[1]))
        rec.update(A=mat(A), B=mat(B), C=mat(C), D=mat(D), poles=eigs_list(poles),
                   Wc=mat(Wc), Wo=mat(Wo), residual_Wc=rc, residual_Wo=ro)
        if rejected:
            rec["rejected_seeds"] = rejected
        out.append(tidy(rec))
    return out, sorted(gram_errors), worst


# ---------------------------------------------------------------------------
# lqr / dlqr
# ---------------------------------------------------------------------------

def lqr_section(problems, discrete):
    out = []
    worst = 0.0
    for src in problems:
        A, B, Q, R, N, X = src["_np"]
        rec = {"name": ("dlqr_" if discrete else "lqr_") + src["name"], "source_problem": src["name"],
               "n": src["n"], "m": src["m"]}
        fn = ct.dlqr if discrete else ct.lqr
        args = (A, B, Q, R) if N is None else (A, B, Q, R, N)
        K, S, E = capture(rec, fn, *args)
        S = np.asarray(S)
        parts = dare_parts if discrete else care_parts
        _, res = parts(A, B, Q, R, N, S)
        worst = max(worst, rel_diff(S, X))
        rec.update(A=mat(A), B=mat(B), Q=mat(Q), R=mat(R), N=None if N is None else mat(N),
                   K=mat(K), S=mat(S), E=eigs_list(E), residual=res)
        out.append(tidy(rec))
    return out, worst


# ---------------------------------------------------------------------------
# lqe / dlqe
# ---------------------------------------------------------------------------

def estimator_problem(rng, n, g, p, discrete, k):
    if discrete:
        A = with_radius(rng.standard_normal((n, n)), rng.uniform(0.5, 1.3))
    else:
        A = rand_a(rng, n, ["mixed", "stable", "unstable"][k % 3])
    # G and QN with dyadic entries (multiples of 1/4 and 1/16) so that G QN G^T is computed
    # exactly and is exactly symmetric: python-control 0.10.2 rejects Q = G QN G^T unless
    # all(Q - Q^T < eps) (absolute), which ordinary rounding violates.
    G = np.round(rng.standard_normal((n, g)) * 4) / 4
    Mq = np.round(rng.standard_normal((g, g)) * 4) / 4
    QN = Mq.T @ Mq + 0.25 * np.eye(g)
    assert np.array_equal(G @ QN @ G.T, (G @ QN @ G.T).T)
    C = rng.standard_normal((p, n))
    return A, G, C, QN, rand_spd(rng, p, ill=(k % 4 == 3))


def lqe_section(discrete):
    out = []
    findings = {"L_vs_predictor": 0.0, "L_vs_innovation": 0.0, "L_vs_PCtRinv": 0.0,
                "P_vs_apriori_dare": 0.0, "nn_error": None}
    dims = [(1, 1, 1), (2, 1, 1), (3, 2, 1), (4, 1, 2), (5, 2, 2), (6, 3, 2), (8, 2, 3),
            (10, 3, 3), (12, 3, 3), (7, 1, 1)]
    nn_dims = [(2, 1, 1), (5, 2, 2), (9, 3, 2)]
    base = 8000 if discrete else 7000
    for k, (n, g, p) in enumerate(dims + nn_dims):
        with_nn = k >= len(dims)
        rejected = []
        attempt = 0
        while True:
            seed = base + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            A, G, C, QN, RN = estimator_problem(rng, n, g, p, discrete, k)
            NN = None
            if with_nn:
                # [[QN, NN], [NN^T, RN]] = W^T W, PSD by construction
                QN, NN, RN = weights_with_cross(rng, g, p, False)
            rec = {"name": "%s_%d_n%d_g%d_p%d" % ("dlqe" if discrete else "lqe", k, n, g, p),
                   "seed": seed, "n": n, "g": g, "p": p}
            try:
                if not with_nn:
                    fn = ct.dlqe if discrete else ct.lqe
                    L, P, E = capture(rec, fn, A, G, C, QN, RN)
                    rec["source"] = "control.%s" % ("dlqe" if discrete else "lqe")
                else:
                    try:
                        (ct.dlqe if discrete else ct.lqe)(A, G, C, QN, RN, NN)
                        raise AssertionError("python-control accepted NN; update the generator")
                    except ct.ControlNotImplemented as e:
                        findings["nn_error"] = "%s: %s" % (type(e).__name__, e)
                    S = G @ NN
                    if discrete:
                        P = capture(rec, sla.solve_discrete_are, A.T, C.T, G @ QN @ G.T, RN, s=S)
                        L = np.linalg.solve(C @ P @ C.T + RN, C @ P @ A.T + S.T).T
                    else:
                        P = capture(rec, sla.solve_continuous_are, A.T, C.T, G @ QN @ G.T, RN, s=S)
                        L = np.linalg.solve(RN, C @ P + S.T).T
                    E = np.linalg.eigvals(A - L @ C)
                    rec["source"] = ("scipy.linalg.solve_%s_are(A^T, C^T, G QN G^T, RN, s=G NN) "
                                     "(python-control 0.10.2 raises ControlNotImplemented for NN)"
                                     % ("discrete" if discrete else "continuous"))
            except (np.linalg.LinAlgError, ValueError) as e:
                rejected.append({"seed": seed, "reason": "%s: %s" % (type(e).__name__, e)})
                continue
            E = np.asarray(E)
            stable = (np.max(np.abs(E)) < 1 - 1e-8) if discrete else (np.max(E.real) < -1e-8)
            if not stable:
                rejected.append({"seed": seed, "reason": "estimator error dynamics not stable"})
                continue
            break
        P = np.asarray(P)
        L = np.atleast_2d(np.asarray(L))
        Nn = np.zeros((n, p)) if NN is None else G @ NN
        if discrete:
            _, res = dare_parts(A.T, C.T, G @ QN @ G.T, RN, None if NN is None else Nn, P)
        else:
            _, res = care_parts(A.T, C.T, G @ QN @ G.T, RN, None if NN is None else Nn, P)
        rec.update(A=mat(A), G=mat(G), C=mat(C), QN=mat(QN), RN=mat(RN),
                   NN=None if NN is None else mat(NN), L=mat(L), P=mat(P), E=eigs_list(E),
                   residual=res)
        if discrete:
            Sinn = C @ P @ C.T + RN
            M = np.linalg.solve(Sinn, C @ P).T                  # P C^T (C P C^T + RN)^-1
            Lp = A @ M                                           # A P C^T (C P C^T + RN)^-1
            Z = P - M @ C @ P                                    # a-posteriori covariance
            rec.update(M_innovation=mat(M), L_predictor=mat(Lp), Z_posterior=mat(sym(Z)))
            if NN is None:
                findings["L_vs_predictor"] = max(findings["L_vs_predictor"], rel_diff(L, Lp))
                findings["L_vs_innovation"] = max(findings["L_vs_innovation"], rel_diff(L, M))
                # a-priori DARE: P = A P A^T - A P C^T S^-1 C P A^T + G QN G^T
                Pn = A @ P @ A.T - Lp @ Sinn @ Lp.T + G @ QN @ G.T
                findings["P_vs_apriori_dare"] = max(findings["P_vs_apriori_dare"], rel_diff(Pn, P))
        elif NN is None:
            findings["L_vs_PCtRinv"] = max(findings["L_vs_PCtRinv"],
                                           rel_diff(L, P @ C.T @ np.linalg.inv(RN)))
        if rejected:
            rec["rejected_seeds"] = rejected
        out.append(tidy(rec))
    return out, findings


# ---------------------------------------------------------------------------
# place
# ---------------------------------------------------------------------------

def rand_poles(rng, n, m, k):
    """Desired poles: real + complex pairs; repeated (multiplicity <= m) when m >= 2."""
    poles = []
    if m >= 2 and n >= 2 and k % 2 == 0:
        mult = int(rng.integers(2, min(m, n) + 1))
        poles += [-float(rng.uniform(0.5, 3.0))] * mult
    while len(poles) < n:
        if n - len(poles) >= 2 and rng.random() < 0.5:
            re, im = -rng.uniform(0.3, 3.0), rng.uniform(0.2, 3.0)
            poles += [complex(re, im), complex(re, -im)]
        else:
            poles.append(-float(rng.uniform(0.2, 4.0)))
    return np.array(poles, dtype=complex)


def pole_error(achieved, desired):
    a, d = np.asarray(achieved, complex), np.asarray(desired, complex)
    cost = np.abs(a[:, None] - d[None, :])
    r, c = linear_sum_assignment(cost)
    return float(np.max(cost[r, c] / np.maximum(np.abs(d[c]), 1.0)))


def place_section():
    dims = [(1, 1), (2, 1), (3, 1), (4, 1), (5, 1), (6, 1), (7, 1), (8, 1), (10, 1),
            (2, 2), (3, 2), (4, 2), (5, 2), (6, 2), (8, 2), (10, 2), (3, 3), (4, 3),
            (5, 3), (6, 3), (7, 3), (8, 3), (9, 3), (10, 3), (9, 2)]
    out = []
    worst = {"scipy": 0.0, "acker": 0.0}
    for k, (n, m) in enumerate(dims):
        rejected = []
        attempt = 0
        while True:
            seed = 9000 + k + RESEED * attempt
            attempt += 1
            rng = np.random.default_rng(seed)
            A = rng.standard_normal((n, n))
            B = rng.standard_normal((n, m))
            Cm = ct.ctrb(A, B)
            sv = np.linalg.svd(Cm, compute_uv=False)
            if sv[-1] / sv[0] < 1e-6:
                rejected.append({"seed": seed, "reason": "controllability matrix ill conditioned"})
                continue
            break
        poles = rand_poles(rng, n, m, k)
        rec = {"name": "place_%d_n%d_m%d" % (k, n, m), "seed": seed, "n": n, "m": m,
               "ctrb_cond": float(sv[0] / sv[-1])}
        res = capture(rec, ssig.place_poles, A, B, poles)
        Ks = res.gain_matrix
        ach = np.linalg.eigvals(A - B @ Ks)
        err = pole_error(ach, poles)
        worst["scipy"] = max(worst["scipy"], err)
        rec.update(A=mat(A), B=mat(B), poles=eigs_list(poles), K_scipy=mat(Ks),
                   achieved_eigs=eigs_list(ach), pole_error_scipy=err,
                   scipy_rtol=float(res.rtol) if np.isfinite(res.rtol) else None,
                   scipy_nb_iter=None if np.isnan(res.nb_iter) else int(res.nb_iter))
        if m == 1 and n <= 8:
            Ka = np.atleast_2d(capture(rec, ct.acker, A, B, poles))
            ea = pole_error(np.linalg.eigvals(A - B @ Ka), poles)
            worst["acker"] = max(worst["acker"], ea)
            rec.update(K_acker=mat(Ka), pole_error_acker=ea)
        else:
            rec.update(K_acker=None, pole_error_acker=None)
        out.append(tidy(rec))
    return out, worst


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------

def sign_check():
    """Check scipy's Lyapunov sign conventions numerically."""
    rng = np.random.default_rng(1)
    A = rng.standard_normal((4, 4)) * 0.3 - np.eye(4)
    Q = sym(rng.standard_normal((4, 4)))
    Xc = sla.solve_continuous_lyapunov(A, -Q)
    Xd = sla.solve_discrete_lyapunov(A, Q)
    return {"solve_continuous_lyapunov(A, -Q): |A X + X A^T + Q|_F": fro(A @ Xc + Xc @ A.T + Q),
            "solve_discrete_lyapunov(A, Q): |A X A^T - X + Q|_F": fro(A @ Xd @ A.T - Xd + Q),
            "solve_discrete_lyapunov(A, Q): |A X A^T - X - Q|_F (wrong sign)": fro(A @ Xd @ A.T - Xd - Q)}


def main():
    care = care_section()
    dare = dare_section()
    lyap = lyap_section()
    dlyap = dlyap_section()
    sylv = sylvester_section()
    gram, gram_errors, gram_worst = gram_section()
    lqr_src = [care[i] for i in (0, 4, 7, 13, 19, 22, 28, 35, 36, 41)]
    dlqr_src = [dare[i] for i in (0, 3, 5, 8, 11, 12, 14, 17, 20, 23)]
    lqr, lqr_vs_care = lqr_section(lqr_src, False)
    dlqr, dlqr_vs_dare = lqr_section(dlqr_src, True)
    lqe, lqe_find = lqe_section(False)
    dlqe, dlqe_find = lqe_section(True)
    place, place_worst = place_section()
    signs = sign_check()
    for rec in care + dare:
        rec.pop("_np")

    dlqe_finding = (
        "python-control 0.10.2 dlqe L == L_predictor = A P C^T (C P C^T + RN)^-1 (max rel. Frobenius "
        "diff %.2e); it is NOT MATLAB's innovation gain M_innovation = P C^T (C P C^T + RN)^-1 "
        "(max rel. diff %.2e). P is the a-priori (predicted, P[k|k-1]) covariance: it satisfies "
        "P = A P A^T - A P C^T (C P C^T + RN)^-1 C P A^T + G QN G^T (max rel. diff %.2e). "
        "E = eig(A - L C) = eig(A (I - M C)). Z_posterior = P - M C P (a-posteriori covariance, "
        "MATLAB dlqe's Z)." % (dlqe_find["L_vs_predictor"], dlqe_find["L_vs_innovation"],
                                dlqe_find["P_vs_apriori_dare"]))
    lqe_finding = ("python-control 0.10.2 lqe L == P C^T RN^-1 (max rel. diff %.2e), P solves "
                   "A P + P A^T - P C^T RN^-1 C P + G QN G^T = 0, E = eig(A - L C)."
                   % lqe_find["L_vs_PCtRinv"])
    meta = {
        "generator": "tools/gen_design_fixtures.py",
        "python": platform.python_version(),
        "control": ct.__version__,
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "sympy": sp.__version__,
        "slycot": "not installed (python-control uses its scipy code paths)",
        "conventions": ("matrices as lists of rows (row-major); complex as [re, im]; eigenvalue/pole "
                        "lists sorted by (re, im) ascending; non-finite floats as \"inf\"/\"-inf\"/"
                        "\"nan\"; absent optional matrices (N, NN, K_acker) are null; state feedback "
                        "u = -K x (closed loop A - B K); estimators x' = A x + L (y - C x) (error "
                        "dynamics A - L C); python-control E lists are re-sorted (python-control "
                        "returns np.linalg.eig order)"),
        "seeds": ("per case np.random.default_rng(seed) with seed = base + case index, bases care 1000, "
                  "dare 2000, lyap 3000, dlyap 4000, sylvester 5000, gram 6000 (np.random.seed(seed) "
                  "before control.rss/drss), lqe 7000, dlqe 8000, place 9000; rejected draws retry "
                  "with seed + %d and are listed per record in rejected_seeds; lqr/dlqr reuse the "
                  "care/dare problems named in source_problem" % RESEED),
        "equations": {
            "care": ("A^T X + X A - (X B + N) R^-1 (B^T X + N^T) + Q = 0, X = "
                     "scipy.linalg.solve_continuous_are(A, B, Q, R, s=N); K = R^-1 (B^T X + N^T); "
                     "closed_loop_eigs = eig(A - B K)"),
            "dare": ("A^T X A - X - (A^T X B + N) (R + B^T X B)^-1 (B^T X A + N^T) + Q = 0, X = "
                     "scipy.linalg.solve_discrete_are(A, B, Q, R, s=N); K = (R + B^T X B)^-1 "
                     "(B^T X A + N^T); closed_loop_eigs = eig(A - B K)"),
            "lyap": "A X + X A^T + Q = 0, X = scipy.linalg.solve_continuous_lyapunov(A, -Q)",
            "dlyap": "A X A^T - X + Q = 0, X = scipy.linalg.solve_discrete_lyapunov(A, Q)",
            "sylvester": "A X + X B = C, X = scipy.linalg.solve_sylvester(A, B, C)",
            "gram": ("continuous: A Wc + Wc A^T + B B^T = 0, A^T Wo + Wo A + C^T C = 0 "
                     "(control.lyap(A, B B^T, method='scipy'), control.lyap(A^T, C^T C, ...)); "
                     "discrete: A Wc A^T - Wc + B B^T = 0, A^T Wo A - Wo + C^T C = 0 "
                     "(control.dlyap(..., method='scipy'))"),
            "lqr": "K, S, E = control.lqr(A, B, Q, R[, N]); S solves the care equation, K = R^-1 (B^T S + N^T), E = eig(A - B K)",
            "dlqr": "K, S, E = control.dlqr(A, B, Q, R[, N]); S solves the dare equation, K = (R + B^T S B)^-1 (B^T S A + N^T), E = eig(A - B K)",
            "lqe": ("x' = A x + G w, y = C x + v, E[w w^T] = QN, E[v v^T] = RN, E[w v^T] = NN; "
                    "A P + P A^T - (P C^T + G NN) RN^-1 (C P + NN^T G^T) + G QN G^T = 0, "
                    "L = (P C^T + G NN) RN^-1, E = eig(A - L C); L, P, E = control.lqe(A, G, C, QN, RN) "
                    "when NN is null, else scipy (see record 'source')"),
            "dlqe": ("x[k+1] = A x + G w, y = C x + v; P = A P A^T - (A P C^T + G NN) (C P C^T + RN)^-1 "
                     "(C P A^T + NN^T G^T) + G QN G^T, L = (A P C^T + G NN) (C P C^T + RN)^-1, "
                     "E = eig(A - L C); L, P, E = control.dlqe(A, G, C, QN, RN) when NN is null, else "
                     "scipy; M_innovation = P C^T (C P C^T + RN)^-1, L_predictor = A P C^T "
                     "(C P C^T + RN)^-1, Z_posterior = P - M_innovation C P (these three ignore NN)"),
            "place": ("K_scipy = scipy.signal.place_poles(A, B, poles).gain_matrix (method 'YT', "
                      "rtol 1e-3, maxiter 30) so eig(A - B K) = poles; K_acker = control.acker(A, B, "
                      "poles) as a 1 x n row (single input, n <= 8; null otherwise); achieved_eigs = "
                      "eig(A - B K_scipy); scipy_rtol / scipy_nb_iter are place_poles' rtol / nb_iter (null "
                      "when scipy reports NaN, e.g. single input); pole_error_* = max over optimally matched pairs of "
                      "|achieved - desired| / max(|desired|, 1)"),
        },
        "residuals": {
            "care": ("||A^T X + X A - T + Q||_F / (||A^T X||_F + ||X A||_F + ||Q||_F + ||T||_F), "
                     "T = (X B + N) R^-1 (B^T X + N^T); lqr uses the same with X = S; lqe the dual "
                     "(A -> A^T, B -> C^T, Q -> G QN G^T, R -> RN, N -> G NN, X -> P)"),
            "dare": ("||A^T X A - X - T + Q||_F / (||A^T X A||_F + ||X||_F + ||T||_F + ||Q||_F), "
                     "T = (A^T X B + N) (R + B^T X B)^-1 (B^T X A + N^T); dlqr / dlqe analogous"),
            "lyap": "||A X + X A^T + Q||_F / (||A X||_F + ||X A^T||_F + ||Q||_F)",
            "dlyap": "||A X A^T - X + Q||_F / (||A X A^T||_F + ||X||_F + ||Q||_F)",
            "sylvester": "||A X + X B - C||_F / (||A X||_F + ||X B||_F + ||C||_F)",
            "gram": "lyap / dlyap residual with Q = B B^T (Wc) or A -> A^T, Q = C^T C (Wo)",
        },
        "condition_estimates": {
            "care": ("Kenney-Hewer style: Ac = A - B K, G = B R^-1 B^T, H solves Ac^T H + H Ac + I = 0 "
                     "(scipy.linalg.solve_continuous_lyapunov(Ac^T, -I)); cond = (||Q||_2 + 2 ||A||_2 "
                     "||X||_2 + ||G||_2 ||X||_2^2) ||H||_2 / ||X||_2 (||X||_2 replaced by 1 if 0). "
                     "With a cross term N, A and Q in the formula are those of the equivalent N-free "
                     "problem, A - B R^-1 N^T and Q - N R^-1 N^T (Ac is unchanged)"),
            "dare": ("Ac = A - B K, G = B R^-1 B^T, H solves Ac^T H Ac - H + I = 0 "
                     "(scipy.linalg.solve_discrete_lyapunov(Ac^T, I)); cond = (||Q||_2 + ||A||_2^2 "
                     "||X||_2 (1 + ||G||_2 ||X||_2)) ||H||_2 / ||X||_2 (||X||_2 -> 1 if 0); with N, "
                     "A and Q replaced as for care"),
            "well_conditioned": "cond < %g and residual < %g" % (COND_LIMIT, RESID_LIMIT),
        },
        "lyapunov_sign_check": signs,
        "gram_check": {
            "control.gram": gram_errors,
            "max_rel_frobenius_diff_control_lyap_vs_scipy_linalg": gram_worst["control_vs_scipy"],
            "max_rel_frobenius_diff_control_lyap_vs_kronecker_solve": gram_worst["control_vs_kron"],
        },
        "lqr_check": {"max_rel_diff_S_vs_care_X": lqr_vs_care, "max_rel_diff_S_vs_dare_X": dlqr_vs_dare},
        "lqe_finding": lqe_finding,
        "dlqe_finding": dlqe_finding,
        "estimator_cross_covariance": ("python-control 0.10.2 lqe/dlqe with NN: %s; NN records "
                                       "are computed with scipy as stated in their 'source'"
                                       % lqe_find["nn_error"]),
        "place_check": {"max_pole_error_scipy": place_worst["scipy"],
                        "max_pole_error_acker": place_worst["acker"]},
        "acceptance": ("care/dare/lqe/dlqe draws are rejected if scipy fails or the closed loop is not "
                       "stable; lyap/dlyap/sylvester need min|li+lj| / min|1-li lj| / min|li+mu_j| >= "
                       "0.05; gram systems need max Re(p) < -1e-2 (continuous) or max|p| < 0.99 "
                       "(discrete); place draws need ctrb sigma_min/sigma_max >= 1e-6"),
    }
    sections = [("care", care), ("dare", dare), ("lyap", lyap), ("dlyap", dlyap),
                ("sylvester", sylv), ("gram", gram), ("lqr", lqr), ("dlqr", dlqr),
                ("lqe", lqe), ("dlqe", dlqe), ("place", place)]

    dumps = lambda o: json.dumps(sanitize(o), allow_nan=False, separators=(",", ":"))
    parts = ['{"meta":' + json.dumps(sanitize(meta), allow_nan=False, indent=1)]
    for key, recs in sections:
        parts.append('"%s":[\n' % key + ",\n".join(dumps(r) for r in recs) + "\n]")
    text = ",\n".join(parts) + "}\n"
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as fh:
        fh.write(text)

    # Reload and summarise.
    with open(OUT) as fh:
        data = json.load(fh)
    print("wrote %s (%d bytes)" % (OUT, len(text.encode())))
    ok = True
    for key, _ in sections:
        recs = data[key]
        resid_keys = [k for k in ("residual", "residual_Wc", "residual_Wo", "pole_error_scipy",
                                  "pole_error_acker") if k in recs[0]]
        line = "%-10s %3d records" % (key, len(recs))
        for rk in resid_keys:
            vals = [r[rk] for r in recs if r[rk] is not None]
            w = max(vals)
            line += "  worst %s %.2e (%s)" % (rk, w, recs[[r[rk] for r in recs].index(w)]["name"])
            limit = 1e-6 if rk.startswith("pole_error") else 1e-10
            ok &= w < limit
        if key in ("care", "dare"):
            line += "  well_conditioned %d/%d, max cond %.2e" % (
                sum(r["well_conditioned"] for r in recs), len(recs), max(r["cond"] for r in recs))
        nres = sum(1 for r in recs if r.get("rejected_seeds"))
        nwarn = sum(1 for r in recs if r.get("warnings"))
        line += "  resampled %d, with warnings %d" % (nres, nwarn)
        print(line)
    print("lyapunov sign check:", signs)
    print("gram:", meta["gram_check"])
    print("lqr:", meta["lqr_check"])
    print(lqe_finding)
    print(dlqe_finding)
    print(meta["estimator_cross_covariance"])
    print("place:", meta["place_check"])
    if not ok:
        print("WARNING: some residual above limit")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
