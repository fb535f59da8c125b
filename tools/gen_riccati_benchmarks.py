#!/usr/bin/env python3
"""Generate reference data for the algebraic Riccati benchmark collections
CAREX (continuous time) and DAREX (discrete time).

Output: tests/fixtures/riccati_benchmarks.json

Sources of the example definitions
----------------------------------
* P. Benner, A.J. Laub, V. Mehrmann, "A collection of benchmark examples for
  the numerical solution of algebraic Riccati equations I: continuous-time
  case", Tech. Report SPC 95_22, TU Chemnitz-Zwickau, 1995 (CAREX).
* P. Benner, A.J. Laub, V. Mehrmann, "... II: discrete-time case",
  Tech. Report SPC 95_23, TU Chemnitz-Zwickau, 1995 (DAREX).
* Their updated versions, J. Abels, P. Benner, "CAREX/DAREX - a collection of
  benchmark examples for continuous-/discrete-time algebraic Riccati
  equations (version 2.0)", SLICOT Working Notes 1999-14 and 1999-16, as
  implemented by the SLICOT routines BB01AD (CAREX) and BB02AD (DAREX),
  SLICOT 5.7, together with the data files of SLICOT-Reference/benchmark_data
  (BB01xxx.dat, BB02xxx.dat).  The numbers read from those data files are
  embedded verbatim at the end of this script (RAW_DATA) and are read with
  the same record structure as the Fortran list-directed READs of BB01AD /
  BB02AD.  The example names ("CAREX 2.3", "DAREX 1.4", ...) follow the
  group.number scheme of BB01AD/BB02AD; the sequential example number of the
  1995 reports is given in each description.

Conventions (as in the JSON file)
---------------------------------
CARE:  0 = A'X + XA - (XB + N) R^{-1} (B'X + N') + Q
DARE:  0 = A'XA - X - (A'XB + N)(R + B'XB)^{-1}(B'XA + N') + Q
N is the cross term (S in BB02AD); N is null when it is zero.  Where the
collection gives Q in factored form Q = C' Q0 C, the product is formed here
in high precision and then rounded.

Reference solutions
-------------------
Every coefficient matrix is first built in mpmath (60 digits) from its
definition and then rounded to float64; the JSON holds the float64 data, and
the reference X is the stabilizing solution *of the equation with exactly
those float64 coefficients*:
* If the collection gives an analytic solution, it is evaluated in mpmath at
  40 digits.  If the parameters are exactly representable in float64 the
  formula solves the stored equation exactly and is used directly.  Otherwise
  it seeds a Newton iteration at 50 digits on the float64 data; when the two
  round to the same float64 matrix X_source says "exact formula", else the
  Newton result is stored and the difference is reported (it is the effect
  of rounding the data, amplified by the conditioning).
* Otherwise X starts from scipy.linalg.solve_continuous_are /
  solve_discrete_are and is refined by Newton's method (Kleinman for CARE,
  Hewer for DARE) in mpmath at 50 digits.  Each Newton correction solves the
  Lyapunov/Stein equation with the closed-loop matrix, first in float64 on
  the 50-digit residual (defect correction) and, if that stalls, in mpmath
  via a complex Schur form (Bartels-Stewart).
Each X is checked in mpmath: relative residual of the 50-digit solution and
of the stored float64 rounding, recorded in meta.verification.

Run from the repository root:

    OPENBLAS_NUM_THREADS=1 python tools/gen_riccati_benchmarks.py

(takes about a minute; the script sets OPENBLAS_NUM_THREADS=1 itself if unset).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json
import platform
import re
import sys
import time
import warnings

import numpy as np
import scipy
import scipy.linalg as sla
import mpmath
from mpmath import mp

BUILD_DPS = 60      # precision used to build the coefficient matrices
EXACT_DPS = 40      # precision for evaluating analytic solutions
NEWTON_DPS = 50     # precision of the Newton refinement
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_PATH = os.path.join(REPO, "tests", "fixtures", "riccati_benchmarks.json")

mp.dps = BUILD_DPS


# ---------------------------------------------------------------------------
# small mpmath helpers
# ---------------------------------------------------------------------------

def mpf(x):
    """mpf from int/str/mpf (strings are decimal and rounded to mp.prec)."""
    return x if isinstance(x, mpmath.mpf) else mp.mpf(x)


def mat(rows):
    return mp.matrix([[mpf(v) for v in r] for r in rows])


def zeros(n, m=None):
    return mp.matrix(n, n if m is None else m)


def eye(n):
    return mp.eye(n)


def diag(vals):
    d = zeros(len(vals))
    for i, v in enumerate(vals):
        d[i, i] = mpf(v)
    return d


def ones(n, m):
    return mp.matrix([[mpf(1)] * m for _ in range(n)])


def fro(M):
    return mp.sqrt(mp.fsum(abs(M[i, j]) ** 2 for i in range(M.rows) for j in range(M.cols)))


def to_np(M):
    return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)], dtype=float)


def from_np(F):
    F = np.atleast_2d(np.asarray(F, dtype=float))
    return mp.matrix([[mp.mpf(float(v)) for v in row] for row in F])


def sym(M):
    return (M + M.T) * mp.mpf(0.5)


def col(vals):
    return mp.matrix([[mpf(v)] for v in vals])


# ---------------------------------------------------------------------------
# Fortran list-directed reading of the embedded SLICOT data files
# ---------------------------------------------------------------------------

_NUM_FIX = re.compile(r"^([+-]?(?:\d+\.?\d*|\.\d+))([+-]\d+)$")


def _fortran_token(tok):
    t = tok.replace("D", "E").replace("d", "E")
    m = _NUM_FIX.match(t)           # e.g. '0.12317-02' (exponent letter omitted)
    if m:
        t = m.group(1) + "E" + m.group(2)
    t = re.sub(r"^([+-]?)\.", r"\g<1>0.", t)   # '-.6D+00' -> '-0.6E+00' (for mpmath)
    float(t)                        # validate
    return t


class FortranReader:
    """Each read(k) starts at a new record (line), consumes k values across as
    many records as needed and discards the rest of the last record, like a
    Fortran list-directed READ.  Blank records are skipped."""

    def __init__(self, text):
        self.lines = text.splitlines()
        self.pos = 0

    def read(self, k):
        vals = []
        while len(vals) < k:
            if self.pos >= len(self.lines):
                raise ValueError("data file exhausted")
            toks = self.lines[self.pos].replace(",", " ").split()
            self.pos += 1
            for t in toks:
                if len(vals) < k:
                    vals.append(_fortran_token(t))
        return vals

    def read_mp(self, k):
        return [mp.mpf(v) for v in self.read(k)]

    def remaining_values(self):
        return sum(len(l.split()) for l in self.lines[self.pos:])


def read_rows(rd, nrows, ncols):
    M = zeros(nrows, ncols)
    for i in range(nrows):
        v = rd.read_mp(ncols)
        for j in range(ncols):
            M[i, j] = v[j]
    return M


# ---------------------------------------------------------------------------
# example definitions
# ---------------------------------------------------------------------------

def V3():
    """V = I - (2/3) ones(3): symmetric orthogonal matrix used in CAREX 2.6
    and DAREX 2.4."""
    return eye(3) - ones(3, 3) * (mpf(2) / 3)


def ex(name, kind, desc, A, B, Q, R, N=None, exact=None, params=None, X_note=None,
       exact_label="exact formula"):
    return dict(name=name, kind=kind, desc=desc, A=A, B=B, Q=Q, R=R, N=N,
                exact=exact, params=params or {}, X_note=X_note, exact_label=exact_label)


# ----------------------------- CAREX -------------------------------------

def carex_examples():
    E = []

    # 1.1  (SPC 95_22 Ex. 1)  Laub 1979, Ex. 1
    E.append(ex("CAREX 1.1", "care",
                "SPC 95_22 Ex. 1 (Laub 1979, Ex. 1): double integrator, Q = diag(1,2). "
                "Exact X = [[2,1],[1,2]].",
                A=mat([[0, 1], [0, 0]]), B=col([0, 1]), Q=diag([1, 2]), R=mat([[1]]),
                exact=lambda: mat([[2, 1], [1, 2]])))

    # 1.2  (Ex. 2)  Laub 1979, Ex. 2
    E.append(ex("CAREX 1.2", "care",
                "SPC 95_22 Ex. 2 (Laub 1979, Ex. 2): uncontrollable-unobservable data. "
                "Exact X = (1+sqrt 2) [[9,6],[6,4]].",
                A=mat([[4, 3], ["-4.5", "-3.5"]]), B=col([1, -1]), Q=mat([[9, 6], [6, 4]]),
                R=mat([[1]]),
                exact=lambda: mat([[9, 6], [6, 4]]) * (1 + mp.sqrt(2))))

    # 1.3  (Ex. 3)  Beale/Shafai 1989, L-1011 aircraft
    rd = FortranReader(RAW_DATA["BB01103.dat"])
    A = read_rows(rd, 4, 4); B = read_rows(rd, 4, 2); Q = read_rows(rd, 4, 4)
    E.append(ex("CAREX 1.3", "care",
                "SPC 95_22 Ex. 3 (Beale/Shafai 1989): model of an L-1011 aircraft. "
                "Data file BB01103.dat; R = I.",
                A=A, B=B, Q=Q, R=eye(2)))

    # 1.4  (Ex. 4)  binary distillation column
    rd = FortranReader(RAW_DATA["BB01104.dat"])
    A = read_rows(rd, 8, 8); B = read_rows(rd, 8, 2); Q = read_rows(rd, 8, 8)
    E.append(ex("CAREX 1.4", "care",
                "SPC 95_22 Ex. 4 (Bhattacharyya et al. 1983): binary distillation column. "
                "Data file BB01104.dat; R = I.",
                A=A, B=B, Q=Q, R=eye(2)))

    # 1.5  (Ex. 5)  tubular ammonia reactor
    rd = FortranReader(RAW_DATA["BB01105.dat"])
    A = read_rows(rd, 9, 9); B = read_rows(rd, 9, 3)
    E.append(ex("CAREX 1.5", "care",
                "SPC 95_22 Ex. 5 (Patnaik et al. 1980): tubular ammonia reactor. "
                "Data file BB01105.dat; Q = I, R = I.",
                A=A, B=B, Q=eye(9), R=eye(3)))

    # 1.6  (Ex. 6)  J-100 jet engine
    rd = FortranReader(RAW_DATA["BB01106.dat"])
    A = read_rows(rd, 30, 30); B = read_rows(rd, 30, 3); C = read_rows(rd, 5, 30)
    E.append(ex("CAREX 1.6", "care",
                "SPC 95_22 Ex. 6 (Davison/Gesing 1978): J-100 jet engine. "
                "Data file BB01106.dat; Q = C'C (C 5x30 from the file), R = I.",
                A=A, B=B, Q=C.T * C, R=eye(3)))

    # 2.1  (Ex. 7)  Arnold/Laub 1984, Ex. 1
    def c21(eps_s, default):
        e = mpf(eps_s)

        def exact():
            ee = mpf(eps_s)
            s = mp.sqrt(1 + ee ** 2)
            x12 = 1 / (2 + s)
            return mat([[(1 + s) / ee ** 2, x12], [x12, (1 - (ee * x12) ** 2) / 4]])
        return ex("CAREX 2.1 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 7 (Arnold/Laub 1984, Ex. 1): (A,B) unstabilizable as eps -> 0. "
                  "A = diag(1,-2), B = [eps;0], Q = C'C with C = [1 1], R = 1. Exact X known. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=diag([1, -2]), B=col([e, 0]), Q=ones(2, 2), R=mat([[1]]),
                  exact=exact, params={"eps": float(e)})
    E += [c21("1e-6", True), c21("1", False)]

    # 2.2  (Ex. 8)  Arnold/Laub 1984, Ex. 3
    def c22(eps_s, default):
        e = mpf(eps_s)
        C = mat([[10, 100]])
        return ex("CAREX 2.2 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 8 (Arnold/Laub 1984, Ex. 3): control weighting R = [[1+eps,1],[1,1]] "
                  "singular as eps -> 0; Q = C'C, C = [10 100]. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=diag(["-0.1", "-0.02"]), B=mat([["0.1", 0], ["0.001", "0.01"]]),
                  Q=C.T * C, R=mat([[1 + e, 1], [1, 1]]), params={"eps": float(e)})
    E += [c22("1e-8", True), c22("1", False)]

    # 2.3  (Ex. 9)  Kenney/Laub/Wette 1989, Ex. 2
    def c23(eps_s, default):
        e = mpf(eps_s)

        def exact():
            ee = mpf(eps_s)
            s = mp.sqrt(1 + 2 * ee)
            return mat([[s / ee, 1], [1, s]])
        return ex("CAREX 2.3 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 9 (Kenney/Laub/Wette 1989, Ex. 2): ARE ill conditioned as eps -> oo. "
                  "A = [[0,eps],[0,0]], B = [0;1], Q = I, R = 1; exact X = [[s/eps,1],[1,s]], s = sqrt(1+2eps). "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=mat([[0, e], [0, 0]]), B=col([0, 1]), Q=eye(2), R=mat([[1]]),
                  exact=exact, params={"eps": float(e)})
    E += [c23("1e6", True), c23("1", False)]

    # 2.4  (Ex. 10)  Bai/Qian 1994
    def c24(eps_s, default):
        e = mpf(eps_s)

        def exact():
            ee = mpf(eps_s)
            d1 = ee + 1
            x1 = (2 * d1 + mp.sqrt(2) * (mp.sqrt(d1 ** 2 + 1) + ee)) / 2
            x2 = x1 / (x1 - d1)
            return mat([[x1, x2], [x2, x1]])
        return ex("CAREX 2.4 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 10 (Bai/Qian 1994): ill-conditioned Hamiltonian as eps -> 0. "
                  "A = [[1+eps,1],[1,1+eps]], G = I given as B = I, R = I; Q = eps^2 I. Exact X known. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=mat([[e + 1, 1], [1, e + 1]]), B=eye(2), Q=eye(2) * e ** 2, R=eye(2),
                  exact=exact, params={"eps": float(e)})
    E += [c24("1e-7", True), c24("1", False)]

    # 2.5  (Ex. 11)  Laub 1992, H-infinity type
    def c25(eps_s, default):
        e = mpf(eps_s)
        extra = ""
        if e == 0:
            extra = (" For eps = 0 the Hamiltonian has eigenvalues +-i: there is NO stabilizing "
                     "solution; X = [[2,1],[1,1]] is the (unique symmetric, non-stabilizing) "
                     "solution with closed-loop eigenvalues +-i, and cond_estimate is null (infinite).")
        return ex("CAREX 2.5 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 11 (Laub 1992): H-infinity-like CARE, Hamiltonian eigenvalues "
                  "+-eps +-i. A = [[3-eps,1],[4,2-eps]], B = [1;1], R = 1, "
                  "Q = [[4eps-11,2eps-5],[2eps-5,2eps-2]] (indefinite). Exact X = [[2,1],[1,1]] for all eps. "
                  + ("Default parameter." if default else "Non-default parameter.") + extra,
                  A=mat([[3 - e, 1], [4, 2 - e]]), B=col([1, 1]),
                  Q=mat([[4 * e - 11, 2 * e - 5], [2 * e - 5, 2 * e - 2]]), R=mat([[1]]),
                  exact=lambda: mat([[2, 1], [1, 1]]), params={"eps": float(e)})
    E += [c25("0", True), c25("1e-6", False), c25("1", False)]

    # 2.6  (Ex. 12)  Petkov et al. 1987
    def c26(eps_s, default):
        e = mpf(eps_s)
        V = V3()

        def exact():
            ee = mpf(eps_s)
            VV = V3()
            t = ee ** 2
            d = [t + mp.sqrt(t ** 2 + 1), 2 * t + mp.sqrt(4 * t ** 2 + ee),
                 3 * t + ee * mp.sqrt(9 * t + 1)]
            return VV * diag(d) * VV
        return ex("CAREX 2.6 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 12 (Petkov et al. 1987): increasingly badly scaled Hamiltonian as eps -> oo. "
                  "V = I - (2/3)ones(3); A = eps V diag(1,2,3) V, B = I, R = eps I (G = I/eps), "
                  "Q = V diag(1/eps,1,eps) V. Exact X = V diag(x1,x2,x3) V. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=V * diag([e, 2 * e, 3 * e]) * V, B=eye(3), Q=sym(V * diag([1 / e, 1, e]) * V),
                  R=eye(3) * e, exact=exact, params={"eps": float(e)})
    E += [c26("1e6", True), c26("1", False)]

    # 2.7  (Ex. 13)  Chow/Kokotovic 1976, magnetic tape
    def c27(eps_s, default):
        e = mpf(eps_s)
        A = zeros(4)
        A[0, 1] = mpf("0.4"); A[1, 2] = mpf("0.345")
        A[2, 1] = mpf("-0.524") / e; A[2, 2] = mpf("-0.465") / e; A[2, 3] = mpf("0.262") / e
        A[3, 3] = -1 / e
        return ex("CAREX 2.7 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 13 (Chow/Kokotovic 1976): magnetic tape control system, singularly "
                  "perturbed with parameter eps; B = [0;0;0;1/eps], Q = C'C, C = [e1'; e3'], R = 1. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=A, B=col([0, 0, 0, 1 / e]), Q=diag([1, 0, 1, 0]), R=mat([[1]]),
                  params={"eps": float(e)})
    E += [c27("1e-6", True), c27("1", False)]

    # 2.8  (Ex. 14)  Arnold/Laub 1984, Ex. 2
    def c28(eps_s, default):
        e = mpf(eps_s)
        A = mat([[-e, 1, 0, 0], [-1, -e, 0, 0], [0, 0, e, 1], [0, 0, -1, e]])
        return ex("CAREX 2.8 eps=%s" % eps_s, "care",
                  "SPC 95_22 Ex. 14 (Arnold/Laub 1984, Ex. 2): poor separation of the closed-loop "
                  "spectrum as eps -> 0. B = ones(4,1), Q = ones(4,4) (C = ones(1,4)), R = 1. "
                  + ("Default parameter." if default else "Non-default parameter."),
                  A=A, B=ones(4, 1), Q=ones(4, 4), R=mat([[1]]), params={"eps": float(e)})
    E += [c28("1e-6", True), c28("1", False)]

    # 2.9  (new in CAREX 2.0)  IFAC benchmark 90-06, Boeing B-767 at flutter condition
    n = 55
    rd = FortranReader(RAW_DATA["BB012091.dat"])
    A = zeros(n)
    for i0 in list(range(0, 28, 2)) + list(range(29, 45, 2)):
        v = rd.read_mp(4)
        A[i0, i0], A[i0, i0 + 1], A[i0 + 1, i0], A[i0 + 1, i0 + 1] = v
    for i in range(n):
        v = rd.read_mp(10)
        for j in range(10):
            A[i, 45 + j] = v[j]
    A[28, 28] = mpf("-5.301")
    B = zeros(n, 2)
    B[47, 0] = mpf("0.8e6"); B[50, 1] = mpf("0.8e6")
    R = diag(["364.7", "14.59"])
    C = zeros(10, n)
    for i in range(6):
        v = rd.read_mp(45)
        for j in range(45):
            C[i, j] = v[j]
    C[6, 46] = 1; C[7, 45] = 1; C[8, 49] = 1; C[9, 48] = 1
    W = zeros(10)
    W[1, 1] = mpf("0.376e-13"); W[2, 2] = mpf("0.120e-12"); W[5, 5] = mpf("0.245e-11")
    E.append(ex("CAREX 2.9", "care",
                "CAREX 2.0 Ex. 2.9 (not in SPC 95_22): IFAC benchmark problem 90-06, LQG design for a "
                "modified Boeing B-767 at flutter condition, optimal state-feedback (LQR) CARE "
                "(BB01AD default IPAR(1)=1). Data file BB012091.dat; Q = C' W C with "
                "W = diag(0, 3.76e-14, 1.2e-12, 0, 0, 2.45e-11, 0, 0, 0, 0), R = diag(364.7, 14.59). "
                "Very badly scaled.",
                A=A, B=B, Q=sym(C.T * W * C), R=R))

    rd = FortranReader(RAW_DATA["BB012092.dat"])
    A = zeros(n)
    for i0 in list(range(0, 28, 2)) + list(range(29, 45, 2)):
        v = rd.read_mp(4)
        A[i0, i0], A[i0 + 1, i0], A[i0, i0 + 1], A[i0 + 1, i0 + 1] = v
    for i in range(n):
        v = rd.read_mp(10)
        for j in range(10):
            A[45 + j, i] = v[j]
    A[28, 28] = mpf("-5.301")
    B = zeros(n, 2)
    for j in range(2):
        v = rd.read_mp(n)
        for i in range(n):
            B[i, j] = v[i]
    R = diag(["0.685e-5", "0.373e3"])
    C = zeros(3, n)
    C[0, 51] = mpf("0.3713"); C[0, 52] = mpf("1.245")
    C[1, 47] = mpf("0.8e6"); C[1, 53] = 1
    C[2, 50] = mpf("0.8e6"); C[2, 54] = 1
    W = diag(["0.28224e5", "0.2742e-4", "0.6854e-3"])
    E.append(ex("CAREX 2.9 filter", "care",
                "CAREX 2.0 Ex. 2.9 (not in SPC 95_22), Kalman-filter CARE variant (BB01AD IPAR(1)=2): "
                "B-767 flutter model, dual data from BB012092.dat; Q = C' W C, W = diag(28224, 2.742e-5, "
                "6.854e-4), R = diag(6.85e-6, 373). Very badly scaled.",
                A=A, B=B, Q=sym(C.T * W * C), R=R))

    # 3.1  (Ex. 15)  string of high speed vehicles
    def c31(l, default):
        n = 2 * l - 1
        A = zeros(n); B = zeros(n, l); C = zeros(l - 1, n)
        for i in range(1, n + 1):
            if i % 2 == 1:
                A[i - 1, i - 1] = -1
                B[i - 1, (i + 1) // 2 - 1] = 1
            else:
                A[i - 1, i - 2] = 1
                A[i - 1, i] = -1
                C[i // 2 - 1, i - 1] = 1
        return ex("CAREX 3.1 l=%d" % l, "care",
                  "SPC 95_22 Ex. 15 (Laub 1979, Ex. 4): string of %d high-speed vehicles, n = 2l-1 = %d, "
                  "m = l; Q = 10 C'C (C selects the l-1 distance states), R = I. %s"
                  % (l, n, "Default size." if default else "Non-default size."),
                  A=A, B=B, Q=C.T * C * 10, R=eye(l), params={"l": l})
    E += [c31(20, True), c31(5, False)]

    # 3.2  (Ex. 16)  circulant matrices
    def c32(n, default):
        A = zeros(n)
        for i in range(n):
            A[i, i] = -2
            A[i, (i + 1) % n] = 1
            A[(i + 1) % n, i] = 1

        def exact():
            # A is circulant with eigenvalues lam_k = -2 + 2cos(2 pi k/n); X = F diag(x_k) F^-1
            # with the scalar CARE 2 lam x - x^2 + 1 = 0 solved for x_k = lam_k + sqrt(lam_k^2 + 1).
            c = [mp.cos(2 * mp.pi * k / n) for k in range(n)]
            x = [-2 + 2 * ck + mp.sqrt(5 - 8 * ck + 4 * ck ** 2) for ck in c]
            first = [mp.fsum(x[k] * mp.cos(2 * mp.pi * k * d / n) for k in range(n)) / n
                     for d in range(n)]
            X = zeros(n)
            for i in range(n):
                for j in range(n):
                    X[i, j] = first[(i - j) % n]
            return X
        return ex("CAREX 3.2 n=%d" % n, "care",
                  "SPC 95_22 Ex. 16 (Laub 1979, Ex. 5): circulant A = tridiag(1,-2,1) with corner "
                  "entries 1; B = R = Q = I (G = I). Exact circulant X via the eigen-decomposition. %s"
                  % ("Default size." if default else "Non-default size."),
                  A=A, B=eye(n), Q=eye(n), R=eye(n), exact=exact, params={"n": n})
    E += [c32(64, True), c32(16, False)]

    # 4.1  (Ex. 17)  Laub 1979, Ex. 6
    def c41(n, default):
        A = zeros(n)
        for i in range(n - 1):
            A[i, i + 1] = 1
        B = zeros(n, 1); B[n - 1, 0] = 1
        Q = zeros(n); Q[0, 0] = 1
        return ex("CAREX 4.1 n=%d" % n, "care",
                  "SPC 95_22 Ex. 17 (Laub 1979, Ex. 6): ill-conditioned CARE; A = nilpotent upper shift, "
                  "B = e_n, Q = e_1 e_1' (q = 1), R = r = 1. Only X(1,n) = X(n,1) = sqrt(q r) = 1 is known "
                  "analytically. %s" % ("Default size." if default else "Non-default size."),
                  A=A, B=B, Q=Q, R=mat([[1]]), params={"n": n, "q": 1.0, "r": 1.0},
                  X_note="check X(1,n) = 1")
    E += [c41(21, True), c41(5, False)]

    # 4.2  (Ex. 18)  Rosen/Wang 1992, 1-D heat flow
    def hat_integral(i, n, lo, hi):
        # integral over [lo, hi] of the linear finite-element hat function centred at i/(n+1)
        h = mpf(1) / (n + 1)
        xl, xc, xr = (i - 1) * h, i * h, (i + 1) * h
        tot = mpf(0)
        a, b = max(lo, xl), min(hi, xc)
        if a < b:
            tot += ((b - xl) ** 2 - (a - xl) ** 2) / (2 * h)
        a, b = max(lo, xc), min(hi, xr)
        if a < b:
            tot += ((xr - a) ** 2 - (xr - b) ** 2) / (2 * h)
        return tot

    def c42(n, default):
        a, bb, cc = mpf("0.01"), mpf(1), mpf(1)
        b_int = (mpf("0.2"), mpf("0.3")); c_int = (mpf("0.2"), mpf("0.3"))
        M = zeros(n); K = zeros(n)
        for i in range(n):
            M[i, i] = mpf(4) / (6 * (n + 1))
            K[i, i] = -2 * a * (n + 1)
            if i + 1 < n:
                M[i, i + 1] = M[i + 1, i] = mpf(1) / (6 * (n + 1))
                K[i, i + 1] = K[i + 1, i] = a * (n + 1)
        Minv = mp.inverse(M)
        bvec = col([bb * hat_integral(i, n, *b_int) for i in range(1, n + 1)])
        cvec = mp.matrix([[cc * hat_integral(i, n, *c_int) for i in range(1, n + 1)]])
        return ex("CAREX 4.2 n=%d" % n, "care",
                  "SPC 95_22 Ex. 18 (Rosen/Wang 1992): LQ control of 1-D heat flow, Galerkin FE "
                  "discretisation with n hat functions; A = M^-1 K (a = 0.01), B = M^-1 b (beta = 1, "
                  "[beta1,beta2] = [0.2,0.3]), Q = c'c (gamma = 1, [gamma1,gamma2] = [0.2,0.3]), R = 1. "
                  "%s" % ("The collection default n = 100 exceeds the 64-state cap; n = 64 is the "
                          "largest size used here." if default else "Non-default size."),
                  A=Minv * K, B=Minv * bvec, Q=cvec.T * cvec, R=mat([[1]]), params={"n": n})
    E += [c42(64, True), c42(20, False)]

    # 4.3  (Ex. 19)  Hench et al. 1995, coupled springs/dashpots/masses
    def c43(l, default):
        mu, delta, kappa = mpf(4), mpf(4), mpf(1)
        n = 2 * l
        A = zeros(n)
        for i in range(l):
            A[i, l + i] = 1
            A[l + i, l + i] = -delta / mu
        t = kappa / mu
        for i in range(l):
            A[l + i, i] = -2 * t if 0 < i < l - 1 else -t
            if i > 0:
                A[l + i, i - 1] = t
            if i < l - 1:
                A[l + i, i + 1] = t
        B = zeros(n, 2)
        B[l, 0] = 1 / mu
        B[n - 1, 1] = -1 / mu
        return ex("CAREX 4.3 l=%d" % l, "care",
                  "SPC 95_22 Ex. 19 (Hench et al. 1995): %d coupled masses, springs and dashpots, "
                  "n = 2l = %d, mu = 4, delta = 4, kappa = 1; B acts on the first and last mass, "
                  "Q = I, R = I. %s" % (l, n, "Default size." if default else "Non-default size."),
                  A=A, B=B, Q=eye(n), R=eye(2), params={"l": l, "mu": 4.0, "delta": 4.0, "kappa": 1.0})
    E += [c43(30, True), c43(5, False)]
    return E


# ----------------------------- DAREX -------------------------------------

def darex_examples():
    E = []

    E.append(ex("DAREX 1.1", "dare",
                "SPC 95_23 Ex. 3 (Van Dooren 1981, Ex. II): singular R = 0. Q = C'C, C = [0 1]. "
                "Exact X = I.",
                A=mat([[2, -1], [1, 0]]), B=col([1, 0]), Q=diag([0, 1]), R=mat([[0]]),
                exact=lambda: eye(2)))

    E.append(ex("DAREX 1.2", "dare",
                "SPC 95_23 Ex. 4 (Ionescu/Weiss 1992): singular R = [[9,3],[3,1]], nonzero cross "
                "term N = S = [[3,1],[-1,7]], indefinite Q = [[-4,-4],[-4,7]]/11.",
                A=mat([[0, 1], [0, -1]]), B=mat([[1, 0], [2, 1]]),
                Q=mat([[-4, -4], [-4, 7]]) / 11, R=mat([[9, 3], [3, 1]]), N=mat([[3, 1], [-1, 7]])))

    E.append(ex("DAREX 1.3", "dare",
                "SPC 95_23 Ex. 5 (Jonckheere 1981): (A,B) controllable, no solution X <= 0; A singular "
                "(nilpotent). Exact X = [[1,2],[2,2+sqrt 5]].",
                A=mat([[0, 1], [0, 0]]), B=col([0, 1]), Q=mat([[1, 2], [2, 4]]), R=mat([[1]]),
                exact=lambda: mat([[1, 2], [2, 2 + mp.sqrt(5)]])))

    def d14(a23, name, note, label):
        A = zeros(3); A[0, 1] = mpf("0.1"); A[1, 2] = mpf(a23)
        B = zeros(3, 2); B[0, 0] = 1; B[2, 1] = 1

        def exact():
            aa = mpf(a23)
            return diag([mpf(10) ** 5, mpf(10) ** 3, aa ** 2 * 1000 - 10])
        return ex(name, "dare",
                  "CAREX/DAREX 2.0 Ex. 1.4 (Sun 1998, not in SPC 95_23): R = diag(0,1) singular, "
                  "Q = diag(1e5, 1e3, -10) indefinite, A nilpotent with A(1,2) = 0.1, A(2,3) = %s. "
                  % a23 + note,
                  A=A, B=B, Q=diag([100000, 1000, -10]), R=diag([0, 1]), exact=exact,
                  exact_label=label)
    E.append(d14("0.01", "DAREX 1.4",
                 "Data as in BB02AD. BB02AD lists X = diag(1e5,1e3,0), which does not satisfy this "
                 "equation (residual 9.9 in entry (3,3)); the solution is X = diag(1e5, 1e3, "
                 "1000*A(2,3)^2 - 10) = diag(1e5, 1e3, -9.9) (closed form derived here from the diagonal "
                 "structure; stabilizing, closed loop nilpotent).",
                 "closed-form solution derived here (BB02AD's listed X is inconsistent)"))
    E.append(d14("0.1", "DAREX 1.4 a23=0.1",
                 "Variant with A(2,3) = 0.1 (as restated in an Octave test script); this is the value for "
                 "which the listed X = diag(1e5, 1e3, 0) is exact. Included because it is unclear which "
                 "A(2,3) the original example (Sun 1998) uses.",
                 "exact formula (X listed in BB02AD)"))

    rd = FortranReader(RAW_DATA["BB02105.dat"])
    A = read_rows(rd, 4, 4); B = read_rows(rd, 4, 2)
    Q0 = mat([["1.87", 0, 0, "-0.244"], [0, "0.744", "0.205", 0], [0, "0.205", "0.589", 0],
              ["-0.244", 0, 0, "1.048"]])
    E.append(ex("DAREX 1.5", "dare",
                "SPC 95_23 Ex. 6 (Ackerson/Fu 1970): satellite control problem. Data file BB02105.dat; "
                "R = I.", A=A, B=B, Q=Q0, R=eye(2)))

    rd = FortranReader(RAW_DATA["BB02106.dat"])
    A = read_rows(rd, 4, 4); B = read_rows(rd, 4, 2)
    E.append(ex("DAREX 1.6", "dare",
                "SPC 95_23 Ex. 7 (Litkouhi 1983): system with slow and fast modes. Data file BB02106.dat; "
                "Q = 0.01 I, R = I.", A=A, B=B, Q=eye(4) * mpf("0.01"), R=eye(2)))

    rd = FortranReader(RAW_DATA["BB02107.dat"])
    A = read_rows(rd, 4, 4); B = read_rows(rd, 4, 4)
    C = mat([[1, 1, 2, 4], [0, 1, 1, 2], [0, 0, 1, 1], [0, 0, 0, 1]])
    W = mat([[2, -1, 0, 0], [-1, 2, -1, 0], [0, -1, 2, 0], [0, 0, 0, 0]])
    E.append(ex("DAREX 1.7", "dare",
                "SPC 95_23 Ex. 8 (Lu/Lin 1993, Ex. 4.3). Data file BB02107.dat; Q = C' W C with "
                "C = [[1,1,2,4],[0,1,1,2],[0,0,1,1],[0,0,0,1]], W = [[2,-1,0,0],[-1,2,-1,0],[0,-1,2,0],[0,0,0,0]]; "
                "R = I.", A=A, B=B, Q=C.T * W * C, R=eye(4)))

    rd = FortranReader(RAW_DATA["BB02108.dat"])
    A = read_rows(rd, 5, 5); B = read_rows(rd, 5, 2)
    E.append(ex("DAREX 1.8", "dare",
                "SPC 95_23 Ex. 9 (Gajic/Shen 1993, Sec. 2.7.4): chemical plant. Data file BB02108.dat; "
                "Q = I, R = I.", A=A, B=B, Q=eye(5), R=eye(2)))

    A = zeros(6)
    A[0, 1] = A[1, 2] = A[3, 4] = A[4, 5] = 1
    B = zeros(6, 2); B[2, 0] = 1; B[5, 1] = 1
    C = mat([[1, 1, 0, 0, 0, 0], [0, 0, 0, 1, -1, 0]])
    S = zeros(6, 2); S[0, 0] = S[1, 0] = S[3, 0] = 1; S[4, 0] = -1
    E.append(ex("DAREX 1.9", "dare",
                "SPC 95_23 Ex. 10 (Davison/Wang 1974): nonzero cross term; A singular (nilpotent). "
                "Q = C'C, R = I + D'D = diag(3,1), N = S = C'D with D = [[1,0],[1,0]].",
                A=A, B=B, Q=C.T * C, R=diag([3, 1]), N=S))

    rd = FortranReader(RAW_DATA["BB02110.dat"])
    A = read_rows(rd, 9, 9); B = read_rows(rd, 9, 3)
    C = zeros(2, 9); C[0, 0] = 1; C[1, 4] = 1
    E.append(ex("DAREX 1.10", "dare",
                "SPC 95_23 Ex. 11 (Patnaik et al. 1980): tubular ammonia reactor (discrete). Data file "
                "BB02110.dat; Q = C' (50 I) C with C = [e1'; e5'], R = I.",
                A=A, B=B, Q=C.T * C * 50, R=eye(3)))

    rd = FortranReader(RAW_DATA["BB02111.dat"])
    A = read_rows(rd, 11, 11); B = read_rows(rd, 11, 2)
    A[9, 9] = 1; A[10, 10] = 1
    C = zeros(4, 11)
    C[0, 5] = 15; C[1, 6] = 7; C[1, 7] = mpf("-5.357"); C[1, 8] = mpf("-3.943")
    C[2, 9] = 1; C[3, 10] = 1
    W = diag(["0.5", 5, "0.5", 5])
    E.append(ex("DAREX 1.11", "dare",
                "DAREX 2.0 Ex. 1.11 (Sima 1996, Sec. 1.2.2; not in SPC 95_23): paper machine model with "
                "error integrators. Data file BB02111.dat; Q = C' diag(0.5,5,0.5,5) C, "
                "R = diag(400,700).", A=A, B=B, Q=C.T * W * C, R=diag([400, 700])))

    A = zeros(13)
    for i in range(10):
        A[i, i + 1] = 1
    A[5, 6] = 0; A[7, 8] = 0
    A[11, 11] = 1; A[12, 12] = 1
    A[11, 0] = mpf("-3.318"); A[12, 0] = mpf("-1.5484")
    A[5, 5] = mpf("0.7788"); A[7, 6] = mpf("-0.4724"); A[12, 6] = mpf("0.3981")
    A[7, 7] = mpf("1.3746"); A[12, 7] = mpf("0.5113"); A[12, 8] = mpf("5.7865")
    A[10, 10] = mpf("0.8071")
    B = zeros(13, 2); B[5, 0] = 1; B[7, 1] = 1
    C = zeros(4, 13)
    C[0, 0] = mpf("3.318"); C[1, 0] = mpf("1.5484"); C[1, 6] = mpf("-0.3981")
    C[1, 7] = mpf("-0.5113"); C[1, 8] = mpf("-5.7865"); C[2, 11] = 1; C[3, 12] = 1
    E.append(ex("DAREX 1.12", "dare",
                "DAREX 2.0 Ex. 1.12 (Sima 1996, Ex. 2.6; not in SPC 95_23): paper machine model with "
                "disturbances. Q = C' diag(0.5,5,0.5,5) C, R = diag(400,700).",
                A=A, B=B, Q=C.T * W * C, R=diag([400, 700])))

    rd = FortranReader(RAW_DATA["BB02113.dat"])
    A = zeros(26)
    A20 = read_rows(rd, 20, 20)
    B20 = read_rows(rd, 20, 6)
    C20 = read_rows(rd, 6, 20)
    qd = [rd.read_mp(1)[0] for _ in range(6)]
    rdg = [rd.read_mp(1)[0] for _ in range(6)]
    B = zeros(26, 6); C = zeros(12, 26)
    for i in range(20):
        for j in range(20):
            A[i, j] = A20[i, j]
        for j in range(6):
            B[i, j] = B20[i, j]
    for i in range(6):
        for j in range(20):
            C[i, j] = C20[i, j]
            A[20 + i, j] = -C20[i, j]
        A[20 + i, 20 + i] = 1
        C[6 + i, 20 + i] = 1
    W = diag([0] * 6 + qd)
    E.append(ex("DAREX 1.13", "dare",
                "DAREX 2.0 Ex. 1.13 (Katayama et al. 1985; not in SPC 95_23): power plant model with "
                "6 integrators appended (A(20+i,1:20) = -C(i,:)). Data file BB02113.dat; Q = C' W C with "
                "W = diag(0,...,0, 2,1,3,3,4,1), R = diag(0.1,0.1,10,0.1,10,1).",
                A=A, B=B, Q=C.T * W * C, R=diag(rdg)))

    def d21(r_s, default):
        r = mpf(r_s)

        def exact():
            rr = mpf(r_s)
            return mat([[9, 6], [6, 4]]) * ((1 + mp.sqrt(1 + 4 * rr)) / 2)
        return ex("DAREX 2.1 r=%s" % r_s, "dare",
                  "SPC 95_23 Ex. 1 (Laub 1979, Ex. 2): uncontrollable-unobservable data, R = r. Exact "
                  "X = (1+sqrt(1+4r))/2 [[9,6],[6,4]]. %s"
                  % ("Default r of DAREX 2.0 (BB02AD)." if default else "r = 1 as in SPC 95_23."),
                  A=mat([[4, 3], ["-4.5", "-3.5"]]), B=col([1, -1]), Q=mat([[9, 6], [6, 4]]),
                  R=mat([[r]]), exact=exact, params={"r": float(r)})
    E += [d21("1e6", True), d21("1", False)]

    def d22(eps_s, default):
        e = mpf(eps_s)
        return ex("DAREX 2.2 eps=%s" % eps_s, "dare",
                  "SPC 95_23 Ex. 2 (Laub 1979, Ex. 3): increasingly ill-conditioned R = "
                  "diag(1/(3 eps), 3 eps). %s"
                  % ("Default eps of DAREX 2.0 (BB02AD)." if default else "eps = 1 as in SPC 95_23."),
                  A=diag(["0.9512", "0.9048"]), B=mat([["4.877", "4.877"], ["-1.1895", "3.569"]]),
                  Q=diag(["0.005", "0.02"]), R=diag([1 / (3 * e), 3 * e]), params={"eps": float(e)})
    E += [d22("1e6", True), d22("1", False)]

    def d23(eps_s, default):
        e = mpf(eps_s)
        return ex("DAREX 2.3 eps=%s" % eps_s, "dare",
                  "SPC 95_23 Ex. 12: increasingly badly scaled system as eps -> oo; A = [[0,eps],[0,0]] "
                  "singular, B = [0;1], Q = I, R = 1. Exact X = diag(1, 1+eps^2). %s"
                  % ("Default parameter." if default else "Non-default parameter."),
                  A=mat([[0, e], [0, 0]]), B=col([0, 1]), Q=eye(2), R=mat([[1]]),
                  exact=lambda: diag([1, 1 + mpf(eps_s) ** 2]), params={"eps": float(e)})
    E += [d23("1e6", True), d23("1", False)]

    def d24(eps_s, default):
        e = mpf(eps_s)
        V = V3()

        def exact():
            ee = mpf(eps_s)
            VV = V3()
            return VV * diag([1, (1 + mp.sqrt(5)) / 2, (9 + mp.sqrt(85)) / 2]) * VV * ee
        return ex("DAREX 2.4 eps=%s" % eps_s, "dare",
                  "SPC 95_23 Ex. 13 (Petkov et al. 1989): increasingly bad scaling as eps -> oo; "
                  "V = I - (2/3)ones(3), A = V diag(0,1,3) V (singular), B = I, R = eps I, Q = eps I. "
                  "Exact X = eps V diag(1, (1+sqrt 5)/2, (9+sqrt 85)/2) V. %s"
                  % ("Default parameter." if default else "Non-default parameter."),
                  A=V * diag([0, 1, 3]) * V, B=eye(3), Q=eye(3) * e, R=eye(3) * e, exact=exact,
                  params={"eps": float(e)})
    E += [d24("1e6", True), d24("1", False)]

    def d25(tau_s, default):
        tau, D, K, r = mpf(tau_s), mpf(1), mpf(1), mpf("0.25")
        alpha = 1 - D / tau
        beta = K * D / tau
        A = zeros(4); A[0, 0] = alpha; A[1, 0] = A[2, 1] = A[3, 2] = 1
        Q = zeros(4); Q[3, 3] = 1

        def exact():
            t = mpf(tau_s)
            al, be, rr = 1 - 1 / t, 1 / t, mpf("0.25")
            be2 = be * be
            tmp = rr * (al + 1) * (al - 1) + be2
            X = eye(4)
            X[0, 0] = (tmp + mp.sqrt(tmp * tmp + 4 * be2 * rr)) / (2 * be2)
            return X
        return ex("DAREX 2.5 tau=%s" % tau_s, "dare",
                  "SPC 95_23 Ex. 14 (Pappas et al. 1980): process control of a paper machine, "
                  "tau = %s, D = 1, K = 1, r = 0.25; alpha = 1 - D/tau, beta = K D/tau; A singular. "
                  "Exact X = diag(x11,1,1,1). %s"
                  % (tau_s, "Default parameters." if default else "Non-default tau."),
                  A=A, B=col([beta, 0, 0, 0]), Q=Q, R=mat([[r]]), exact=exact,
                  params={"tau": float(tau), "D": 1.0, "K": 1.0, "r": 0.25})
    E += [d25("1e8", True), d25("10", False)]

    def d41(n, default):
        A = zeros(n)
        for i in range(n - 1):
            A[i, i + 1] = 1
        B = zeros(n, 1); B[n - 1, 0] = 1
        return ex("DAREX 4.1 n=%d" % n, "dare",
                  "SPC 95_23 Ex. 15 (Pappas et al. 1980, Ex. 3): A = nilpotent upper shift (singular), "
                  "B = e_n, Q = I, R = r = 1. Exact X = diag(1,...,n). %s"
                  % ("The collection default n = 100 exceeds the 64-state cap; n = 64 is the "
                     "largest size used here." if default else "Non-default size."),
                  A=A, B=B, Q=eye(n), R=mat([[1]]), exact=lambda: diag(list(range(1, n + 1))),
                  params={"n": n, "r": 1.0})
    E += [d41(64, True), d41(10, False)]
    return E


# ---------------------------------------------------------------------------
# Riccati residuals, Newton refinement (mpmath)
# ---------------------------------------------------------------------------

def residual(kind, D, X, norm_scale=False):
    """Return (Res, Ac, scale).  By default scale is the sum of the Frobenius
    norms of the terms of the equation; with norm_scale=True it is the
    norm-product bound  CARE: ||Q|| + 2||A|| ||X|| + ||G|| ||X||^2 (+ cross-term
    parts),  DARE: ||Q|| + ||X|| + ||A||^2 ||X|| + (||B|| ||X|| ||A|| + ||N||)^2
    ||(R + B'XB)^-1||  (all Frobenius norms)."""
    A, B, Q, R, N = D["A"], D["B"], D["Q"], D["R"], D["N"]
    if kind == "care":
        Rinv = mp.inverse(R)
        XBN = X * B if N is None else X * B + N
        K = Rinv * XBN.T
        nl = XBN * K
        AtX = A.T * X
        Res = AtX + X * A - nl + Q
        if norm_scale:
            nX = fro(X)
            scale = fro(Q) + 2 * fro(A) * nX + fro(B * Rinv * B.T) * nX ** 2
            if N is not None:
                scale += 2 * nX * fro(B * Rinv * N.T) + fro(N * Rinv * N.T)
        else:
            scale = fro(Q) + 2 * fro(AtX) + fro(nl)
    else:
        XA = X * A
        M1 = B.T * XA if N is None else B.T * XA + N.T
        W = R + B.T * X * B
        Winv = mp.inverse(W)
        K = Winv * M1
        nl = M1.T * K
        AtXA = A.T * XA
        Res = AtXA - X - nl + Q
        if norm_scale:
            nX = fro(X)
            nN = 0 if N is None else fro(N)
            scale = fro(Q) + nX + fro(A) ** 2 * nX + (fro(B) * nX * fro(A) + nN) ** 2 * fro(Winv)
        else:
            scale = fro(Q) + fro(X) + fro(AtXA) + fro(nl)
    Ac = A - B * K
    return sym(Res), Ac, scale


def _schur_lists(F):
    Qs, T = mp.schur(F)
    n = F.rows
    Tl = [[T[i, j] for j in range(n)] for i in range(n)]
    return Qs, Tl


def mp_lyap(kind, Ac, C):
    """Solve in mpmath  Ac' D + D Ac = C  (care)  or  Ac' D Ac - D = C  (dare)
    via the complex Schur form of F = Ac' (Bartels-Stewart / Kitagawa)."""
    n = Ac.rows
    F = Ac.T
    Qs, T = _schur_lists(F)
    Wm = Qs.H * C * Qs
    Wl = [[Wm[i, j] for j in range(n)] for i in range(n)]
    Tc = [[mp.conj(T[i][j]) for j in range(n)] for i in range(n)]
    Y = [[mp.mpf(0)] * n for _ in range(n)]
    if kind == "care":
        for i in reversed(range(n)):
            for j in reversed(range(n)):
                s = Wl[i][j]
                if i + 1 < n:
                    s -= mp.fdot([T[i][k] for k in range(i + 1, n)], [Y[k][j] for k in range(i + 1, n)])
                if j + 1 < n:
                    s -= mp.fdot(Y[i][j + 1:], Tc[j][j + 1:])
                Y[i][j] = s / (T[i][i] + Tc[j][j])
    else:
        V = [[mp.mpf(0)] * n for _ in range(n)]
        for i in reversed(range(n)):
            for j in reversed(range(n)):
                s = Wl[i][j]
                if i + 1 < n:
                    s -= mp.fdot([T[i][k] for k in range(i + 1, n)], [V[k][j] for k in range(i + 1, n)])
                if j + 1 < n:
                    s -= T[i][i] * mp.fdot(Y[i][j + 1:], Tc[j][j + 1:])
                Y[i][j] = s / (T[i][i] * Tc[j][j] - 1)
            for j in range(n):
                V[i][j] = mp.fdot(Y[i][j:], Tc[j][j:])
    Ym = mp.matrix(Y)
    Dm = Qs * Ym * Qs.H
    out = zeros(n)
    for i in range(n):
        for j in range(n):
            out[i, j] = mp.re(Dm[i, j])
    return sym(out)


def float_lyap(kind, Ac, C):
    Af = to_np(Ac)
    Cf = to_np(C)
    if kind == "care":
        Df = sla.solve_continuous_lyapunov(Af.T, Cf)          # Ac' D + D Ac = C
    else:
        Df = sla.solve_discrete_lyapunov(Af.T, -Cf)           # Ac' D Ac - D = C
    Df = 0.5 * (Df + Df.T)
    if not np.all(np.isfinite(Df)):
        raise FloatingPointError("non-finite Lyapunov solution")
    return from_np(Df)


def newton(kind, D, X0, dps=NEWTON_DPS, maxit=60, log=None):
    """Newton (Kleinman / Hewer) refinement at `dps` digits.  Returns
    (X, info).  Inner solves: float64 defect correction, switching to the
    mpmath Schur solver when convergence stalls."""
    with mp.workdps(dps):
        X = sym(X0)
        target = mp.mpf(10) ** (-(dps - 6))
        use_mp = False
        hist = []
        best = None
        it = 0
        stall = 0
        for it in range(maxit):
            Res, Ac, scale = residual(kind, D, X)
            rel = fro(Res) / scale
            hist.append(float(rel))
            if best is None or rel < best[0]:
                best = (rel, X)
            if rel < target:
                break
            if len(hist) >= 2 and hist[-1] > 0.05 * hist[-2]:
                stall += 1
            if stall >= 2 and not use_mp:
                use_mp = True
                stall = 0
                if log:
                    log("    switching to mpmath Schur-based inner solves (it %d, rel %.2e)" % (it, rel))
            elif stall >= 4 and use_mp:
                break
            try:
                Dx = mp_lyap(kind, Ac, -Res) if use_mp else float_lyap(kind, Ac, -Res)
            except Exception as exc:  # pragma: no cover - diagnostic path
                if use_mp:
                    raise
                if log:
                    log("    float inner solve failed (%s); using mpmath" % exc)
                use_mp = True
                Dx = mp_lyap(kind, Ac, -Res)
            X = sym(X + Dx)
        rel, X = best
        return X, {"iterations": it, "final_rel_residual": float(rel), "mp_inner": use_mp,
                   "history": [float("%.3e" % h) for h in hist]}


def rel_residual(kind, D, X, dps=NEWTON_DPS, norm_scale=True):
    with mp.workdps(dps):
        Res, Ac, scale = residual(kind, D, X, norm_scale=norm_scale)
        return float(fro(Res) / scale)


def closed_loop(kind, D, X, dps=NEWTON_DPS):
    with mp.workdps(dps):
        return residual(kind, D, X)[1]


def is_stabilizing(kind, Ac):
    n = Ac.rows
    if n <= 30:
        with mp.workdps(NEWTON_DPS):
            ev = mp.eig(Ac, left=False, right=False)
            if kind == "care":
                worst = max(mp.re(l) for l in ev)
                return bool(worst < -mp.mpf(10) ** -25), float(worst)
            worst = max(abs(l) for l in ev)
            return bool(worst < 1 - mp.mpf(10) ** -25), float(worst)
    ev = np.linalg.eigvals(to_np(Ac))
    if kind == "care":
        worst = float(np.max(ev.real))
        return bool(worst < -1e-12 * max(1.0, np.abs(ev).max())), worst
    worst = float(np.max(np.abs(ev)))
    return bool(worst < 1 - 1e-12), worst


# ---------------------------------------------------------------------------
# condition estimate (float64)
# ---------------------------------------------------------------------------

def cond_estimate(kind, Df, Xf, Acf):
    A, B, Q, R, N = Df["A"], Df["B"], Df["Q"], Df["R"], Df["N"]
    n = A.shape[0]
    note = ""
    nrm = lambda M: float(np.linalg.norm(M, 2))
    singular_R = abs(np.linalg.det(R)) <= 1e-14 * max(1.0, np.linalg.norm(R, 2)) ** R.shape[0] \
        or np.linalg.cond(R) > 1e15
    if kind == "care" or not singular_R:
        Rinv = np.linalg.inv(R)
        G = B @ Rinv @ B.T
        As, Qs = A, Q
        if N is not None:
            As = A - B @ Rinv @ N.T
            Qs = Q - N @ Rinv @ N.T
            note = "cond uses A - B R^-1 N', Q - N R^-1 N' (cross term eliminated)"
    else:
        W = R + B.T @ Xf @ B
        G = B @ np.linalg.solve(W, B.T)
        As, Qs = A, Q
        note = "R singular: cond uses G = B (R + B'XB)^-1 B' in place of B R^-1 B'"
    I = np.eye(n)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            if kind == "care":
                H = sla.solve_continuous_lyapunov(Acf.T, -I)
            else:
                H = sla.solve_discrete_lyapunov(Acf.T, I)
    except Exception:
        return None, note
    if not np.all(np.isfinite(H)):
        return None, note
    nX = nrm(Xf)
    if kind == "care":
        c = (nrm(Qs) + 2 * nrm(As) * nX + nrm(G) * nX ** 2) * nrm(H) / nX
    else:
        c = (nrm(Qs) + nrm(As) ** 2 * nX * (1 + nrm(G) * nX)) * nrm(H) / nX
    if not np.isfinite(c):
        return None, note
    return float(c), note


# ---------------------------------------------------------------------------
# scipy comparison
# ---------------------------------------------------------------------------

def scipy_solve(kind, Df):
    A, B, Q, R, N = Df["A"], Df["B"], Df["Q"], Df["R"], Df["N"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if kind == "care":
            return sla.solve_continuous_are(A, B, Q, R, s=N)
        return sla.solve_discrete_are(A, B, Q, R, s=N)


# ---------------------------------------------------------------------------
# driver
# ---------------------------------------------------------------------------

def round_data(e):
    Df = {k: (None if e[k] is None else to_np(e[k])) for k in ("A", "B", "Q", "R", "N")}
    for k in ("Q", "R"):
        Df[k] = 0.5 * (Df[k] + Df[k].T)
    if Df["N"] is not None and not np.any(Df["N"]):
        Df["N"] = None
    return Df


def mp_data(Df):
    return {k: (None if v is None else from_np(v)) for k, v in Df.items()}


def rows(M):
    return [[float(v) for v in r] for r in np.asarray(M)]


def process(e, log):
    kind = e["kind"]
    t0 = time.time()
    Df = round_data(e)
    D = mp_data(Df)
    n, m = Df["B"].shape
    ver = {}

    # scipy reference attempt
    scipy_err_msg = None
    try:
        Xs = scipy_solve(kind, Df)
        if not np.all(np.isfinite(Xs)):
            raise FloatingPointError("non-finite result")
    except Exception as exc:
        Xs = None
        scipy_err_msg = "%s: %s" % (type(exc).__name__, str(exc).splitlines()[0] if str(exc) else "")

    X_source = None
    X_final = None
    if e["exact"] is not None:
        with mp.workdps(EXACT_DPS):
            Xe = e["exact"]()
        Xe = mp.matrix(Xe)
        rel_e = rel_residual(kind, D, Xe)
        ver["exact_formula_rel_residual_on_float64_data"] = rel_e
        if rel_e < 1e-35:
            X_final = X_hp = Xe
            X_source = "%s (mpmath, %d digits)" % (e["exact_label"], EXACT_DPS)
            ver["method"] = "exact formula; float64 data represent the parameters exactly"
        else:
            Xn, info = newton(kind, D, Xe, log=log)
            ver["newton"] = info
            X_hp = Xn
            with mp.workdps(NEWTON_DPS):
                diff = float(fro(Xn - Xe) / fro(Xn))
            ver["exact_vs_float64_data_rel_diff"] = diff
            if np.array_equal(to_np(Xn), to_np(Xe)):
                X_final = Xe
                X_source = "%s (mpmath, %d digits)" % (e["exact_label"], EXACT_DPS)
                ver["method"] = ("exact formula; 50-digit Newton solution for the float64-rounded data "
                                 "rounds to the same float64 matrix (rel diff %.1e)" % diff)
            else:
                X_final = Xn
                X_source = ("mpmath Newton %d digits on the float64 data, seeded by the %s "
                            "(which, for the unrounded parameters, differs by rel %.1e)"
                            % (NEWTON_DPS, e["exact_label"], diff))
                ver["method"] = X_source
    else:
        if Xs is None:
            raise RuntimeError("%s: no exact solution and scipy failed (%s)" % (e["name"], scipy_err_msg))
        Xn, info = newton(kind, D, from_np(Xs), log=log)
        ver["newton"] = info
        X_final = X_hp = Xn
        X_source = "mpmath Newton (%s) %d digits, started from scipy" % (
            "Kleinman" if kind == "care" else "Hewer", NEWTON_DPS)
        ver["method"] = X_source

    Xf = to_np(X_final)
    Xf = 0.5 * (Xf + Xf.T)
    ver["rel_residual_highprec_X"] = rel_residual(kind, D, X_hp)
    ver["rel_residual_float64_X"] = rel_residual(kind, D, from_np(Xf))
    ver["rel_residual_float64_X_termwise"] = rel_residual(kind, D, from_np(Xf), norm_scale=False)

    Ac = closed_loop(kind, D, X_final)
    stab, worst = is_stabilizing(kind, Ac)
    ver["closed_loop_max_real_part" if kind == "care" else "closed_loop_spectral_radius"] = worst
    cond, cnote = cond_estimate(kind, Df, Xf, to_np(Ac)) if stab else (None, "no stabilizing solution")
    if cnote:
        ver["cond_note"] = cnote

    if Xs is not None:
        scipy_rel = float(np.linalg.norm(Xs - Xf) / np.linalg.norm(Xf))
    else:
        scipy_rel = None
        ver["scipy_error"] = scipy_err_msg

    if e["X_note"] == "check X(1,n) = 1":
        ver["check_X_1n_minus_sqrt_qr"] = float(X_final[0, n - 1] - 1)

    desc = e["desc"]
    sv = np.linalg.svd(Df["A"], compute_uv=False)
    if sv[-1] <= 1e-14 * max(sv[0], 1e-300):
        desc += " A is singular."
    if scipy_rel is None:
        desc += " scipy failed (%s); scipy_rel_error is null." % scipy_err_msg
    if cnote and stab:
        desc += " (" + cnote + ")"

    rec = {
        "name": e["name"],
        "description": desc,
        "n": int(n),
        "m": int(m),
        "A": rows(Df["A"]),
        "B": rows(Df["B"]),
        "Q": rows(Df["Q"]),
        "R": rows(Df["R"]),
        "N": None if Df["N"] is None else rows(Df["N"]),
        "X": rows(Xf),
        "X_source": X_source,
        "cond_estimate": cond,
        "scipy_rel_error": scipy_rel,
        "has_stabilizing_solution": bool(stab),
    }
    ver["seconds"] = round(time.time() - t0, 1)
    log("  %-26s n=%-3d m=%-3d cond=%-10s scipy=%-10s res(f64 X)=%.1e  %s  [%.0fs]" % (
        e["name"], n, m, "%.2e" % cond if cond is not None else "null",
        "%.2e" % scipy_rel if scipy_rel is not None else "null",
        ver["rel_residual_float64_X"], "stab" if stab else "NOT-STAB", ver["seconds"]))
    return rec, ver


SKIPPED = [
    {"name": "CAREX 4.4",
     "reason": "Lang/Penzl 1994 rotating axle: default l = 211 gives n = 2l-1 = 421 states (> 64 cap), "
               "and the data (mu, delta, gamma, kappa vectors) exist only for that size in BB01404.dat."},
    {"name": "generalized (descriptor, E != I) examples",
     "reason": "none: neither CAREX nor DAREX (SPC 95_22/95_23, BB01AD/BB02AD) contains examples with "
               "an E matrix, so none had to be skipped for that reason."},
]


def main():
    if not os.path.isdir(os.path.join(REPO, "tests", "fixtures")):
        sys.exit("tests/fixtures not found next to tools/: run the copy inside a kendali clone")
    log = lambda s: print(s, flush=True)
    care, dare, verification = [], [], {}
    t0 = time.time()
    for group, builder in (("care", carex_examples), ("dare", darex_examples)):
        log("building %s examples" % group.upper())
        with mp.workdps(BUILD_DPS):
            exs = builder()
        for e in exs:
            rec, ver = process(e, log)
            (care if group == "care" else dare).append(rec)
            verification[e["name"]] = ver

    worst_f64 = max(v["rel_residual_float64_X"] for v in verification.values())
    worst_hp = max(v["rel_residual_highprec_X"] for v in verification.values())
    worst_tw = max(v["rel_residual_float64_X_termwise"] for v in verification.values())
    meta = {
        "title": "CAREX / DAREX algebraic Riccati benchmark examples with high-precision reference solutions",
        "generator": "tools/gen_riccati_benchmarks.py",
        "sources": [
            "P. Benner, A.J. Laub, V. Mehrmann: A collection of benchmark examples for the numerical solution "
            "of algebraic Riccati equations I: continuous-time case. Tech. Report SPC 95_22, "
            "TU Chemnitz-Zwickau, 1995 (CAREX).",
            "P. Benner, A.J. Laub, V. Mehrmann: ... II: discrete-time case. Tech. Report SPC 95_23, "
            "TU Chemnitz-Zwickau, 1995 (DAREX).",
            "J. Abels, P. Benner: CAREX / DAREX - collections of benchmark examples for continuous-/"
            "discrete-time algebraic Riccati equations (version 2.0), SLICOT Working Notes 1999-14 / 1999-16.",
            "SLICOT 5.7 routines BB01AD (CAREX) and BB02AD (DAREX) and the data files "
            "SLICOT-Reference/benchmark_data/BB01*.dat, BB02*.dat (numbers embedded in the generator).",
        ],
        "naming": "Names use the group.number scheme of CAREX/DAREX 2.0 (BB01AD/BB02AD); the sequential "
                  "example number of SPC 95_22 / 95_23 is given in each description. Suffixes give the "
                  "parameter value (eps, r, tau) or size (n, l).",
        "equations": {
            "care": "0 = A'X + XA - (XB + N) R^{-1} (B'X + N') + Q",
            "dare": "0 = A'XA - X - (A'XB + N)(R + B'XB)^{-1}(B'XA + N') + Q",
        },
        "reference_method": (
            "Coefficients are built from their definitions in mpmath (%d digits), rounded to float64 and "
            "stored; X is the stabilizing solution of the equation with exactly the stored float64 "
            "coefficients. Analytic solutions are evaluated in mpmath at %d digits; where the float64 "
            "data do not represent the parameters exactly they seed a %d-digit Newton iteration on the "
            "float64 data and the formula value is kept only if both round to the same float64 matrix. "
            "Examples without an analytic solution start from scipy.linalg.solve_continuous_are / "
            "solve_discrete_are and are refined by Newton's method (Kleinman / Hewer) at %d digits; "
            "corrections are obtained by float64 defect correction or, if that stalls, by an mpmath "
            "complex-Schur Lyapunov/Stein solver. X is rounded to float64 (symmetrized)."
            % (BUILD_DPS, EXACT_DPS, NEWTON_DPS, NEWTON_DPS)),
        "relative_residual_definition": (
            "rel_residual_*: ||Res(X)||_F / (||Q|| + 2||A|| ||X|| + ||B R^-1 B'|| ||X||^2) for CARE and "
            "||Res(X)||_F / (||Q|| + ||X|| + ||A||^2 ||X|| + (||B|| ||X|| ||A|| + ||N||)^2 ||(R+B'XB)^-1||) "
            "for DARE (Frobenius norms); rel_residual_float64_X_termwise divides instead by the sum of the "
            "norms of the individual terms (||Q|| + ||A'X|| + ||XA|| + ||nonlinear term||, resp. "
            "||Q|| + ||X|| + ||A'XA|| + ||nonlinear term||). All evaluated in mpmath at %d digits with the "
            "stored float64 coefficients; 'highprec' is the unrounded reference, 'float64' the stored X."
            % NEWTON_DPS),
        "max_rel_residual_float64_X": worst_f64,
        "max_rel_residual_highprec_X": worst_hp,
        "max_rel_residual_float64_X_termwise": worst_tw,
        "cond_estimate": (
            "CARE: Ac = A - B R^-1 (B'X + N'), G = B R^-1 B', Ac'H + H Ac + I = 0, cond = (||Q||_2 + "
            "2||A||_2||X||_2 + ||G||_2||X||_2^2) ||H||_2/||X||_2. DARE: Ac = A - B (R+B'XB)^-1 (B'XA+N'), "
            "Ac'H Ac - H + I = 0, cond = (||Q||_2 + ||A||_2^2 ||X||_2 (1 + ||G||_2 ||X||_2)) ||H||_2/||X||_2 "
            "with G = B R^-1 B'. With a cross term and nonsingular R, A and Q are replaced by A - B R^-1 N' "
            "and Q - N R^-1 N'. If R is singular (DAREX 1.1, 1.2, 1.4) G = B (R + B'XB)^-1 B' is used. "
            "Computed in float64 from the reference X. null when no stabilizing solution exists (infinite)."),
        "scipy_rel_error": "||X_scipy - X_ref||_F / ||X_ref||_F with scipy.linalg.solve_continuous_are / "
                           "solve_discrete_are (default options, s = N); null if scipy raised an error.",
        "nullable_fields": "N (no cross term), cond_estimate (no stabilizing solution), "
                           "scipy_rel_error (scipy failed).",
        "has_stabilizing_solution": "closed-loop eigenvalues of the reference X checked in mpmath "
                                    "(n <= 30) or float64; false means X is a non-stabilizing solution.",
        "skipped": SKIPPED,
        "uncertain_definitions": [
            "DAREX 1.4: BB02AD sets A(2,3) = 0.01 but lists X = diag(1e5,1e3,0), which solves the DARE only "
            "for A(2,3) = 0.1. Both variants are included ('DAREX 1.4' with the BB02AD data and its true "
            "solution diag(1e5,1e3,-9.9); 'DAREX 1.4 a23=0.1' with the listed X).",
            "CAREX 2.9: the weighting W = diag(0, 3.76e-14, 1.2e-12, 0, 0, 2.45e-11, 0, 0, 0, 0) is taken "
            "literally from BB01AD's packed-storage assignments; the original IFAC 90-06 report was not "
            "consulted.",
            "CAREX/DAREX 2.0 default parameters differ from SPC 95_23 for DAREX 2.1 (r = 1e6 vs 1) and "
            "DAREX 2.2 (eps = 1e6 vs 1); both values are included.",
        ],
        "versions": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
            "mpmath": mpmath.__version__,
        },
        "verification": verification,
        "generation_seconds": None,
    }
    meta["generation_seconds"] = round(time.time() - t0, 1)
    out = {"meta": meta, "care": care, "dare": dare}
    os.makedirs(os.path.dirname(OUT_PATH), exist_ok=True)
    text = json.dumps(out, indent=1, allow_nan=False)
    # put each innermost list of numbers (a matrix row) on one line
    # (only lists spanning several lines match: JSON strings never contain raw newlines)
    text = re.sub(r"\[\n\s*(-?[0-9][-0-9.eE+]*(?:,\n\s*-?[0-9][-0-9.eE+]*)*)\n\s*\]",
                  lambda mo: "[" + ", ".join(x.strip() for x in mo.group(1).split(",")) + "]", text)
    json.loads(text)  # sanity check
    with open(OUT_PATH, "w") as fh:
        fh.write(text + "\n")
    log("wrote %s: %d CARE, %d DARE examples; max rel residual of float64 X = %.2e (%.0f s)"
        % (OUT_PATH, len(care), len(dare), worst_f64, time.time() - t0))


# ---------------------------------------------------------------------------
# Numbers from SLICOT-Reference/benchmark_data (verbatim file contents)
# ---------------------------------------------------------------------------

RAW_DATA = {}
RAW_DATA["BB01103.dat"] = """\
   0.000D+00   1.000D+00   0.000D+00   0.000D+00
   0.000D+00  -1.890D+00   3.900D-01  -5.530D+00
   0.000D+00  -3.400D-02  -2.980D+00   2.430D+00
   3.400D-02  -1.100D-03  -9.900D-01  -2.100D-01
   0.000D+00   0.000D+00
   3.600D-01  -1.600D+00
  -9.500D-01  -3.200D-02
   3.000D-02   0.000D+00
   2.313D+00   2.727D+00   6.880D-01   2.300D-02
   2.727D+00   4.271D+00   1.148D+00   3.230D-01
   6.880D-01   1.148D+00   3.130D-01   1.020D-01
   2.300D-02   3.230D-01   1.020D-01   8.300D-02
"""

RAW_DATA["BB01104.dat"] = """\
  -9.910D-01   5.290D-01   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00
   5.220D-01  -1.051D+00   5.960D-01   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00
   0.000D+00   5.220D-01  -1.118D+00   5.960D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   5.220D-01  -1.548D+00   7.180D-01
0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   9.220D-01  -1.640D+00
7.990D-01   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   9.220D-01
-1.721D+00   9.010D-01   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
9.220D-01  -1.823D+00   1.021D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   9.220D-01  -1.943D+00
   3.840D-03  -2.880D-03
   4.000D-03  -3.040D-03
   3.760D-02  -2.800D-03
   3.080D-03  -2.320D-03
   2.360D-03  -3.320D-03
   2.880D-03  -3.820D-03
   3.080D-03  -4.120D-03
   3.000D-03  -3.960D-03
   1.000D+00   0.000D+00   0.000D+00   0.000D+00   5.000D-01
0.000D+00   0.000D+00   1.000D-01
   0.000D+00   1.000D+00   0.000D+00   0.000D+00   1.000D-01
0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   1.000D+00   0.000D+00   0.000D+00
5.000D-01   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   1.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00
   5.000D-01   1.000D-01   0.000D+00   0.000D+00   1.000D-01
0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   5.000D-01   0.000D+00   0.000D+00
1.000D-01   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   1.000D-01   0.000D+00
   1.000D-01   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   1.000D-01
"""

RAW_DATA["BB01105.dat"] = """\
  -4.019D+00   5.120D+00   0.000D+00   0.000D+00  -2.082D+00   0.000D+00
0.000D+00   0.000D+00   8.700D-01
  -3.460D-01   9.860D-01   0.000D+00   0.000D+00  -2.340D+00   0.000D+00
0.000D+00   0.000D+00   9.700D-01
  -7.909D+00   1.5407D+01  -4.069D+00   0.000D+00  -6.450D+00   0.000D+00
0.000D+00   0.000D+00   2.680D+00
  -2.1816D+01   3.5606D+01  -3.390D-01  -3.870D+00  -1.780D+01   0.000D+00
0.000D+00   0.000D+00   7.390D+00
  -6.0196D+01   9.8188D+01  -7.907D+00   3.400D-01  -5.3008D+01   0.000D+00
0.000D+00   0.000D+00   2.040D+01
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   9.400D+01  -1.472D+02
0.000D+00   5.320D+01   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   9.400D+01
-1.472D+02   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   1.280D+01
0.000D+00  -3.160D+01   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   1.280D+01   0.000D+00
0.000D+00   1.880D+01  -3.160D+01
   1.000D-02  -1.100D-02  -1.510D-01
   3.000D-03  -2.100D-02   0.000D+00
   9.000D-03  -5.900D-02   0.000D+00
   2.400D-02  -1.620D-01   0.000D+00
   6.800D-02  -4.450D-01   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
"""

RAW_DATA["BB01106.dat"] = """\
  -4.328D+00   1.714D-01   5.376D+00   4.016D+02  -7.246D+02
-1.933D+00   1.020D+00  -9.820D-01   9.990D-01   1.521D+00  -4.062D+00
9.567D+00   1.008D+01  -6.017D-01  -1.312D-01   9.602D-02  -4.570D-02
0.000D+00  -4.516D+02   0.000D+00   0.000D+00  -1.058D+02   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -4.402D-01  -5.643D+00   1.275D+02  -2.335D+02  -4.343D+02
2.659D+01   2.040D+00  -2.592D+00   1.132D+01   1.090D+01  -4.071D+00
-5.739D-02  -6.063D-01  -7.488D-02  -5.936D-01  -9.602D-02   1.114D-01
0.000D+00  -5.461D+02   0.000D+00   0.000D+00  -6.575D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   1.038D+00   6.073D+00  -1.650D+02  -4.483D+00   1.049D+03
-8.245D+01  -5.314D+00   5.097D+00  -9.389D-03   1.352D-01   5.638D+00
2.246D-02   1.797D-01   2.407D-02   1.100D+00   2.743D-02   2.153D-01
0.000D+00   1.362D+03   0.000D+00   0.000D+00   1.346D+01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   5.304D-01  -1.086D-01   1.313D+02  -5.783D+02   1.020D+02
-9.240D+00  -1.146D+00  -2.408D+00  -3.081D+00  -4.529D+00   5.707D+00
-2.346D-01  -2.111D+00  -2.460D-01  -4.686D-01  -3.223D-01   3.262D-01
0.000D+00   2.080D+02   0.000D+00   0.000D+00  -2.888D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   8.476D-03  -1.563D-02   5.602D-02   1.573D+00  -1.005D+01
1.952D-01  -8.804D-03  -2.110D-02   2.090D-03  -5.256D-02  -4.077D-02
-9.182D-03  -5.178D-02   3.425D-02   4.995D-03  -1.256D-02   9.948D-03
0.000D+00  -9.839D+01   0.000D+00   0.000D+00   5.069D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   8.350D-01  -1.249D-02  -3.567D-02  -6.074D-01   3.765D+01
-1.979D+01  -1.813D-01  -2.952D-02  -1.953D-02  -1.622D-01  -6.439D-03
-2.346D-02  -2.201D-01  -2.514D-02  -3.749D-03  -3.351D-02   2.728D-02
0.000D+00   7.162D+01   0.000D+00   0.000D+00   9.608D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   6.768D-01  -1.264D-02  -9.683D-02  -3.567D-01   8.024D+01
-8.239D-02  -2.047D+01  -3.928D-02   1.878D-02  -2.129D-01  -9.337D-03
-3.144D-02  -2.919D-01  -3.370D-02   8.873D-02  -4.458D-02   1.716D-02
0.000D+00   7.171D+01   0.000D+00   0.000D+00   8.571D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -9.696D-02   8.666D-01   1.687D+01   1.051D+00  -1.023D+02
2.966D+01   5.943D-01  -1.997D+01   2.253D-02   1.701D-01   8.371D-03
2.645D-02   2.560D-01   2.835D-02  -3.749D-02   3.635D-02  -7.741D-02
0.000D+00  -1.412D+02   0.000D+00   0.000D+00  -8.215D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -8.785D-03  -1.636D-02   1.847D-01   2.169D-01  -8.420D+00
7.003D-01   5.666D-02   6.623D+00  -4.999D+01   6.760D-02   3.946D+01
4.991D-03   8.983D-02   5.349D-03   0.000D+00   1.372D-02   3.855D-02
0.000D+00  -7.710D+00   0.000D+00   0.000D+00  -4.371D-02   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.298D-04  -2.430D-04   2.718D-03   3.214D-03  -1.246D-01
1.037D-02   8.395D-04   9.812D-02  -6.666D-01  -6.657D-01   5.847D-01
6.654D-05   1.347D-03   7.131D-05   0.000D+00   2.057D-04   5.707D-04
0.000D+00  -1.144D-01   0.000D+00   0.000D+00  -6.359D-04   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.207D+00  -6.717D+00   2.626D+01   1.249D+01  -1.269D+03
1.030D+02   7.480D+00   3.684D+01   2.854D-01   2.332D+00  -4.765D+01
3.406D-01   3.065D+00   3.624D-01  -4.343D-01   4.681D-01   5.727D+00
0.000D+00  -1.745D+03   0.000D+00   0.000D+00  -8.940D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -2.730D-02  -4.539D-01  -5.272D+01   1.988D+02  -2.809D+01
2.243D+00   1.794D-01   9.750D+00  -9.627D+00  -9.557D+00   3.848D+01
-5.001D+01   1.011D-01   1.203D-02  -4.686D-02   1.715D-02   1.392D-01
0.000D+00  -2.430D+01   0.000D+00   0.000D+00  -2.736D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.206D-03  -2.017D-02  -2.343D+00   8.835D+00  -1.248D+00
9.975D-02   8.059D-03   4.333D-01  -4.278D-01  -4.245D-01   1.710D+00
-2.000D+00  -1.996D+00   5.349D-04  -1.999D-03   7.544D-04   6.172D-03
0.000D+00  -1.082D+00   0.000D+00   0.000D+00  -1.183D-02   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.613D-01  -2.469D-01  -2.405D+01   2.338D+01   1.483D+02
1.638D+00   1.385D-01   4.488D+00  -4.414D+00  -4.354D+00   1.766D+01
-3.113D+00  -3.018D+00  -1.977D+01  -4.999D-02   1.509D-02   6.777D-02
0.000D+00   1.660D+01   0.000D+00   0.000D+00   3.980D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.244D-02   3.020D-02  -1.198D-01  -4.821D-02   5.575D+00
-4.525D-01   1.981D+01   1.249D-01  -1.127D-03  -6.760D-03   1.835D-02
-9.981D-04  -1.347D-02  -1.070D-03  -2.000D+01  -2.057D-03   1.880D-03
0.000D+00   9.147D+00   0.000D+00   0.000D+00  -8.241D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
  -1.653D+00   1.831D+00  -3.822D+00   1.134D+02   3.414D+02
-2.734D+01  -2.040D+00  -6.166D-01   5.004D-01  -1.437D-01  -2.416D+00
-1.073D-01  -1.078D+00   3.053D+01   1.989D+01  -5.016D+01   1.677D-01
0.000D+00   4.358D+02   0.000D+00   0.000D+00  -5.994D+01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
1.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00  -5.000D+02
-6.000D+01   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   1.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   1.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00  -3.600D+03  -7.080D+02  -1.0672D+02   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   1.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
1.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00  -1.200D+04  -5.240D+03
-1.500D+02   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   3.330D+01   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00  -3.330D+01   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   2.000D+01   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00  -2.000D+01   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   2.000D+01   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00  -2.000D+01   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   2.000D+01
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00  -2.000D+01   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
6.450D-01   6.450D-01   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
1.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
-8.940D-01  -8.940D-01   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00  -3.060D-01
-1.860D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   5.000D+02   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   3.600D+03   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   1.200D+04
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   0.000D+00   0.000D+00   0.000D+00
   4.865D-01  -6.741D-01   5.392D+00   9.542D+01   2.403D+01
1.052D+01   8.190D-01  -4.492D-01   5.195D-01   8.437D-01  -1.863D+00
5.709D-02   4.815D-01   3.428D+00   2.161D+00   7.681D-02  -6.777D-02
0.000D+00  -4.205D+02   0.000D+00   0.000D+00   3.297D+01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   1.383D-02   2.789D-06   0.000D+00   0.000D+00  -1.081D-02
-5.545D-05   4.722D-05   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   1.282D-04
0.000D+00   3.353D-01   0.000D+00   0.000D+00   6.804D-01   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   1.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   7.418D-05   5.496D-06   4.790D-06   1.478D-04  -1.504D-02
-6.503D-05   8.820D-05   4.999D-06   3.434D-06   2.727D-05   1.128D-06
4.002D-06   3.673D-05   4.290D-06  -4.958D-06   5.609D-06   1.030D-06
0.000D+00  -1.193D-02   0.000D+00   0.000D+00  -5.806D-03   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
   1.538D-05   1.201D-04  -2.579D-03  -1.609D-04   1.618D-02
-1.071D-03  -9.561D-05  -5.503D-06  -3.732D-06  -2.996D-05  -1.234D-06
-4.380D-06  -4.024D-05  -4.721D-06   5.324D-06  -6.103D-06   8.109D-06
0.000D+00   2.328D-02   0.000D+00   0.000D+00   1.178D-04   0.000D+00
0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00   0.000D+00
0.000D+00
"""

RAW_DATA["BB012091.dat"] = """\
   0.1015D+00 -0.1977D+02 0.1977D+02 0.1015D+00
   -0.23202D-01 -0.92543D-01 0.92543D-01 -0.23202D-01
   -0.3165D+00 -0.1433D+02 0.1433D+02 -0.3165D+00
   -0.3892D+00 -0.2229D+02 0.2229D+02 -0.3892D+00
   -0.9883D+00 -0.3616D+02 0.3616D+02 -0.9883D+00
   -0.1342D+01 -0.2547D+01 0.2457D+01 -0.1342D+01
   -0.2312D+01 -0.2151D+02 0.2151D+02 -0.2312D+01
   -0.2792D+01 -0.2671D+02 0.2671D+02 -0.2792D+01
   -0.2796D+01 -0.6379D+02 0.6379D+02 -0.2796D+01
   -0.3332D+01 -0.5637D+02 0.5637D+02 -0.3332D+01
   -0.3418D+01 -0.8867D+02 0.8867D+02 -0.3418D+01
   -0.4441D+01 -0.6945D+02 0.6945D+02 -0.4441D+01
   -0.5108D+01 -0.5339D+02 0.5339D+02 -0.5108D+01
   -0.5199D+01 -0.5064D+02 0.5064D+02 -0.5199D+01
   -0.5670D+01 -0.9296D+02 0.9296D+02 -0.5670D+01
   -0.6197D+01 -0.4000D+02 0.4000D+02 -0.6197D+01
   -0.8177D+01 -0.1661D+02 0.1661D+02 -0.8177D+01
   -0.8221D+01 -0.1391D+03 0.1391D+03 -0.8221D+01
   -0.1035D+02 -0.1630D+03 0.1630D+03 -0.1035D+02
   -0.1172D+02 -0.1093D+03 0.1093D+03 -0.1172D+02
   -0.1179D+02 -0.3046D+03 0.3046D+03 -0.1179D+02
   -0.3327D+02 0.000D+00 0.000D+00 -0.2212D+03
   -0.197D+04 0.6796D+01 -0.1334D+00 -0.1429D+04 0.1803D+02 -0.1517D+00 0.000D+00 -0.3158D+01 0.000D+00 0.000D+00
   -0.2665D+04 0.7196D+01 -0.1568D+00 -0.2222D+04 -0.2684D+01 -0.50292D-01 0.000D+00 0.1779D+01 0.000D+00 0.000D+00
   0.5869D+03 0.17334D-02 -0.43119D-04 0.119D+03 0.48611D-03 -7.4279D-06 0.000D+00 0.53132D-02 0.000D+00 0.000D+00
   -0.5011D+03 0.41488D-02 -0.80848D-04 -0.1059D+03 0.10274D-02 -0.11816D-04 0.000D+00 0.80111D-02 0.000D+00 0.000D+00
   0.1345D+03 -0.2690D+00 0.49694D-02 -0.1468D+03 -0.7097D+00 0.12317-02 0.000D+00 0.1066D+00 0.000D+00 0.000D+00
   -0.1645D+03 0.4627D+00 -0.84320D-02 0.1960D+03 0.1345D+01 -0.39645D-02 0.000D+00 -0.4078D+00 0.000D+00 0.000D+00
   0.6085D+03 -0.1835D+01 0.36978D-01 0.1751D+03 -0.1082D+01 0.11391D-01 0.000D+00 0.1001D+00 0.000D+00 0.000D+00
   -0.7754D+02 0.1595D+00 -0.20525D-02 0.9616D+01 0.6370D+00 -0.28823D-02 0.000D+00 -0.1571D+00 0.000D+00 0.000D+00
   -0.1117D+04 0.4615D+01 -0.84286D-01 -0.3414D+02 0.6425D+01 -0.49071D-01 0.000D+00 -0.1060D+01 0.000D+00 0.000D+00
   0.1790D+04 -0.3752D+01 0.71871D-01 -0.2227D+03 0.1899D+01 -0.15192D-01 0.000D+00 0.4854D+00 0.000D+00 0.000D+00
   -0.13858D+05 0.5550D+00 -0.12727D-01 -0.2014D+04 -0.50439D-01 0.10263D-02 0.000D+00 -0.2733D+01 0.000D+00 0.000D+00
   0.15010D+05 -0.3138D+01 0.65016D-01 0.2668D+04 -0.1060D+01 0.11647D-01 0.000D+00 0.2067D+01 0.000D+00 0.000D+00
   -0.21697D+05 0.6146D+02 -0.1286D+01 -0.3652D+04 0.5074D+01 -0.1277D+00 0.000D+00 0.3001D+01 0.000D+00 0.000D+00
   0.19966D+05 -0.5356D+02 0.1121D+01 0.2881D+04 -0.2677D+02 0.2540D+00 0.000D+00 0.3544D+01 0.000D+00 0.000D+00
   -0.2861D+04 0.1314D+02 -0.2426D+00 -0.1080D+04 0.4849D+02 -0.3712D+00 0.000D+00 -0.7199D+01 0.000D+00 0.000D+00
   0.6583D+04 -0.1932D+02 0.3841D+00 -0.3883D+04 -0.1293D+02 0.10825D-01 0.000D+00 0.7207D+01 0.000D+00 0.000D+00
   -0.2212D+04 -0.1228D+02 0.1229D+00 -0.1647D+04 -0.5130D+01 0.20187D-01 0.000D+00 0.6186D+00 0.000D+00 0.000D+00
   0.6321D+04 -0.2717D+02 0.2049D+00 -0.1045D+04 -0.1559D+02 0.64588D-01 0.000D+00 0.1076D+01 0.000D+00 0.000D+00
   0.13964D+05 -0.1724D+02 0.35851D-01 0.5620D+03 -0.2548D+02 0.1072D+00 0.000D+00 0.2821D+01 0.000D+00 0.000D+00
   0.2382D+04 -0.2008D+02 0.3605D+00 0.9026D+03 -0.1623D+01 0.77575D-01 0.000D+00 -0.7866D+00 0.000D+00 0.000D+00
   -0.3037D+03 0.2624D+01 -0.1208D+00 0.1129D+04 0.4399D+01 -0.27240D-01 0.000D+00 -0.1111D+00 0.000D+00 0.000D+00
   0.5428D+03 0.5789D+00 0.1194D+00 -0.1258D+04 -0.6993D+01 0.29297D-01 0.000D+00 0.1509D+01 0.000D+00 0.000D+00
   -0.5271D+03 -0.3601D+02 0.3072D+00 -0.1267D+04 0.7583D+01 -0.65626D-02 0.000D+00 -0.3659D+00 0.000D+00 0.000D+00
   0.2658D+04 0.3812D+01 -0.37101D-01 -0.4911D+02 -0.4347D+01 -0.84969D-02 0.000D+00 0.8635D+00 0.000D+00 0.000D+00
   0.25341D+05 -0.3645D+02 0.4514D+00 0.4360D+04 -0.1313D+03 0.8394D+00 0.000D+00 0.7433D+01 0.000D+00 0.000D+00
   0.6538D+04 -0.2856D+02 0.3244D+00 0.3790D+04 0.9071D+02 -0.3495D+00 0.000D+00 -0.1536D+02 0.000D+00 0.000D+00
   0.42048D+05 -0.5943D+02 0.7558D+00 0.2501D+04 -0.1739D+02 0.1113D+00 0.000D+00 0.4570D+01 0.000D+00 0.000D+00
   0.2106D+03 -0.3951D+02 0.5076D+00 -0.4704D+03 -0.1875D+02 0.1395D+00 0.000D+00 -0.2771D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.1251D+01 0.000D+00 0.000D+00
   0.9942D+03 0.1357D+02 -0.21971D-01 0.8284D+03 0.1290D+02 -0.36967D-01 0.000D+00 -0.5031D+00 0.000D+00 0.000D+00
   0.7692D+03 0.1060D+02 -0.92043D-01 0.810D+03 0.1907D+02 -0.81012D-01 0.000D+00 -0.4524D+00 0.000D+00 0.000D+00
   0.42702D+05 -0.1207D+03 0.1940D+01 -0.3077D+04 0.3590D+02 -0.2467D+00 0.000D+00 -0.1592D+01 0.000D+00 0.000D+00
   -0.76982D+05 0.1406D+03 -0.2796D+01 -0.3483D+03 -0.3856D+02 0.1981D+00 0.000D+00 0.1956D+01 0.000D+00 0.000D+00
   -0.2888D+03 -0.9428D+00 0.23831D-01 -0.1499D+04 0.9758D+00 -0.41943D-01 0.000D+00 -0.5981D+01 0.000D+00 0.000D+00
   -0.2237D+04 0.8455D+01 -0.1565D+00 -0.6578D+04 0.4950D+02 -0.4980D+00 0.000D+00 -0.1088D+02 0.000D+00 0.000D+00
   -0.16942D+05 0.9443D+02 -0.1144D+01 -0.6089D+02 0.2221D+00 -0.11955D-01 0.000D+00 -0.1121D+01 0.000D+00 0.000D+00
   -0.12513D+05 0.6802D+02 -0.6821D+00 -0.2937D+02 0.4639D+00 -0.99611D-02 0.000D+00 0.1532D+00 0.000D+00 0.000D+00
   0.5748D+04 -0.3578D+02 0.2067D+00 -0.3931D+02 -0.6830D+00 0.78189D-02 0.000D+00 -0.4254D+00 0.000D+00 0.000D+00
   -0.14657D+05 0.2168D+03 -0.6615D+00 0.1234D+03 0.9043D+01 -0.87434D-01 0.000D+00 -0.7886D+00 0.000D+00 0.000D+00
   -0.4089D+04 -0.2581D+03 -0.1059D+01 0.3303D+02 -0.2040D+01 0.23536D-01 0.000D+00 -0.1053D+00 0.000D+00 0.000D+00
   0.7940D+04 0.309D+03 0.1175D+01 0.6104D+02 0.2311D+01 -0.28729D-01 0.000D+00 -0.2007D+01 0.000D+00 0.000D+00
   0.9582D+04 0.3730D+02 -0.31126D-01 0.1409D+03 0.2627D+01 -0.18542D-01 0.000D+00 0.1886D+00 0.000D+00 0.000D+00
   0.9474D+04 0.4140D+02 -0.50827D-01 0.1563D+03 0.3098D+01 -0.22171D-01 0.000D+00 0.92049D-02 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -.1707D+02 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.3783D+02 0.000D+00 0.000D+00
   0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   -0.800D+06 -0.608D+05 -0.1060D+04 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.160D+08 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 -0.800D+06 -0.608D+05 -0.106D+04 0.000D+00 0.000D+00 0.000D+00 -0.160D+08
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.2668D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 -0.1033D+01 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.200D+02 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.200D+02
  -2.804D+02  -1.892D+02   5.494D+01   6.424D+01   1.512D+02
9.386D+01   1.599D+02   7.045D+01  -1.180D+02  -2.986D+01   1.028D+02
1.018D+02   6.202D+00  -1.980D+01  -2.041D+02  -1.685D+02   3.807D+01
1.706D+01   2.375D+02   2.533D+02   7.799D+00   9.762D+01  -2.915D+01
5.759D+00  -3.332D+01  -7.012D+00  -1.035D+02  -1.396D+02  -1.590D+02
-3.260D+02   2.870D+02   1.471D+01  -1.149D+01   9.388D+01   2.032D+02
-1.189D+00   1.220D+00   1.539D+00   8.601D-01   3.222D+00   6.416D+00
6.052D-01  -5.647D-01  -9.782D+01  -1.384D+00
  -1.0116D+04  -9.214D+03   1.9756D+04   2.1545D+04   1.3993D+04
1.7694D+04  -2.984D+03  -3.842D+03  -1.7279D+04   1.314D+03
3.2923D+04   3.3817D+04  -1.082D+03   3.076D+03  -3.8871D+04
-3.6494D+04  -7.038D+03   1.1182D+04   8.002D+03   1.035D+04
-5.7674D+04  -5.852D+04  -9.678D+03  -1.7572D+04  -4.136D+03
-4.930D+02   1.527D+02  -2.391D+03  -5.4007D+04   1.4065D+04
-1.8204D+04  -4.219D+03  -1.617D+03   4.2055D+04   3.361D+04
9.583D+01  -5.303D+02  -4.239D+02  -8.047D+01   5.805D+02   6.674D+02
-2.059D+01   2.840D+01  -3.2517D+04  -1.345D+03
  -3.5918D+04  -1.8298D+04   1.444D+03   2.675D+03   1.6733D+04
7.989D+03   3.4725D+04   1.1489D+04   3.528D+03   9.170D+03
3.849D+03   3.825D+03  -3.369D+03  -1.0423D+04  -4.762D+03  -1.033D+03
-8.833D-01   4.619D+03   3.448D+03   1.303D+03  -1.6288D+04
9.174D+02  -6.520D+03  -4.420D+03   1.3953D+04   1.0935D+04
-1.2971D+04   2.265D+03  -6.697D+03  -6.6463D+04   5.9803D+04
-4.749D+03  -3.525D+03  -6.148D+03   2.489D+04   1.376D+02  -1.595D+03
-2.912D+03  -2.036D+02   2.433D+03   3.134D+03  -1.706D+02   2.024D+02
-1.4519D+04  -6.912D+02
  -1.008D+00  -5.628D+00   2.226D+01   2.473D+01   5.633D+00
1.759D+01   6.685D+00  -1.131D+00  -1.783D+01  -4.323D+00   3.701D+01
3.872D+01  -4.403D+00  -3.027D+00  -2.742D+01  -2.376D+01  -1.345D+01
2.659D+00  -4.980D+01  -4.830D+01  -3.752D+01  -3.655D+01   3.951D+00
-4.938D+00   6.345D+00   5.479D+00   2.588D+01   3.474D+01  -6.223D+01
-1.069D+01   1.005D+01  -1.666D+01  -2.834D+00   5.584D+01   2.873D+01
2.784D-01  -1.598D+00  -2.559D+00  -3.003D-01   1.781D+00   2.065D+00
-1.941D-01   2.183D-01  -3.576D+01  -1.258D+00
   8.616D+03  -5.767D+02   1.146D+03   1.214D+03  -8.700D+02
3.613D+03  -3.028D+03   1.084D+03   8.362D+03   5.560D+03   1.935D+03
2.152D+03   8.302D+02  -8.823D+02   1.1555D+04   9.656D+03   6.609D+02
2.046D+03   8.408D+03   7.455D+03  -6.012D+03  -5.724D+03  -3.113D+03
-2.967D+03   1.288D+03   5.832D+02  -6.625D+03  -5.544D+03  -2.987D+03
2.461D+03  -3.217D+03   2.832D+03   3.242D+02   7.562D+03  -1.2172D+04
9.422D+00  -2.731D+01   5.400D-01  -7.739D-01   1.479D+01   5.506D+00
-2.632D+00   2.610D+00   1.184D+03  -3.855D+01
  -3.685D+03   1.359D+03   5.464D+02   6.059D+02   7.167D+01
-1.539D+03   2.550D+03  -5.998D+02   2.060D+03   1.803D+03   7.868D+02
9.115D+02  -8.997D+02  -5.404D+02  -1.427D+03  -1.640D+03  -6.931D+02
3.405D+03   1.955D+03   5.308D+02  -1.239D+03  -1.711D+03  -5.337D+03
-5.925D+03   7.784D+03   6.242D+03  -8.377D+03  -2.130D+03  -2.052D+03
8.424D+03  -8.033D+03   1.596D+02  -1.013D+03  -4.374D+03   9.713D+03
-4.164D+01  -7.796D+00   2.011D+01   2.514D+01   5.685D+01  -2.029D+02
1.613D+00   1.493D+00  -7.454D+03  -4.712D+02
"""

RAW_DATA["BB012092.dat"] = """\
   0.1015D+00 -0.1977D+02 0.1977D+02 0.1015D+00
   -0.23202D-01 -0.92543D-01 0.92543D-01 -0.23202D-01
   -0.3165D+00 -0.1433D+02 0.1433D+02 -0.3165D+00
   -0.3892D+00 -0.2229D+02 0.2229D+02 -0.3892D+00
   -0.9883D+00 -0.3616D+02 0.3616D+02 -0.9883D+00
   -0.1342D+01 -0.2547D+01 0.2457D+01 -0.1342D+01
   -0.2312D+01 -0.2151D+02 0.2151D+02 -0.2312D+01
   -0.2792D+01 -0.2671D+02 0.2671D+02 -0.2792D+01
   -0.2796D+01 -0.6379D+02 0.6379D+02 -0.2796D+01
   -0.3332D+01 -0.5637D+02 0.5637D+02 -0.3332D+01
   -0.3418D+01 -0.8867D+02 0.8867D+02 -0.3418D+01
   -0.4441D+01 -0.6945D+02 0.6945D+02 -0.4441D+01
   -0.5108D+01 -0.5339D+02 0.5339D+02 -0.5108D+01
   -0.5199D+01 -0.5064D+02 0.5064D+02 -0.5199D+01
   -0.5670D+01 -0.9296D+02 0.9296D+02 -0.5670D+01
   -0.6197D+01 -0.4000D+02 0.4000D+02 -0.6197D+01
   -0.8177D+01 -0.1661D+02 0.1661D+02 -0.8177D+01
   -0.8221D+01 -0.1391D+03 0.1391D+03 -0.8221D+01
   -0.1035D+02 -0.1630D+03 0.1630D+03 -0.1035D+02
   -0.1172D+02 -0.1093D+03 0.1093D+03 -0.1172D+02
   -0.1179D+02 -0.3046D+03 0.3046D+03 -0.1179D+02
   -0.3327D+02 0.000D+00 0.000D+00 -0.2212D+03
   -0.197D+04 0.6796D+01 -0.1334D+00 -0.1429D+04 0.1803D+02 -0.1517D+00 0.000D+00 -0.3158D+01 0.000D+00 0.000D+00
   -0.2665D+04 0.7196D+01 -0.1568D+00 -0.2222D+04 -0.2684D+01 -0.50292D-01 0.000D+00 0.1779D+01 0.000D+00 0.000D+00
   0.5869D+03 0.17334D-02 -0.43119D-04 0.119D+03 0.48611D-03 -7.4279D-06 0.000D+00 0.53132D-02 0.000D+00 0.000D+00
   -0.5011D+03 0.41488D-02 -0.80848D-04 -0.1059D+03 0.10274D-02 -0.11816D-04 0.000D+00 0.80111D-02 0.000D+00 0.000D+00
   0.1345D+03 -0.2690D+00 0.49694D-02 -0.1468D+03 -0.7097D+00 0.12317-02 0.000D+00 0.1066D+00 0.000D+00 0.000D+00
   -0.1645D+03 0.4627D+00 -0.84320D-02 0.1960D+03 0.1345D+01 -0.39645D-02 0.000D+00 -0.4078D+00 0.000D+00 0.000D+00
   0.6085D+03 -0.1835D+01 0.36978D-01 0.1751D+03 -0.1082D+01 0.11391D-01 0.000D+00 0.1001D+00 0.000D+00 0.000D+00
   -0.7754D+02 0.1595D+00 -0.20525D-02 0.9616D+01 0.6370D+00 -0.28823D-02 0.000D+00 -0.1571D+00 0.000D+00 0.000D+00
   -0.1117D+04 0.4615D+01 -0.84286D-01 -0.3414D+02 0.6425D+01 -0.49071D-01 0.000D+00 -0.1060D+01 0.000D+00 0.000D+00
   0.1790D+04 -0.3752D+01 0.71871D-01 -0.2227D+03 0.1899D+01 -0.15192D-01 0.000D+00 0.4854D+00 0.000D+00 0.000D+00
   -0.13858D+05 0.5550D+00 -0.12727D-01 -0.2014D+04 -0.50439D-01 0.10263D-02 0.000D+00 -0.2733D+01 0.000D+00 0.000D+00
   0.15010D+05 -0.3138D+01 0.65016D-01 0.2668D+04 -0.1060D+01 0.11647D-01 0.000D+00 0.2067D+01 0.000D+00 0.000D+00
   -0.21697D+05 0.6146D+02 -0.1286D+01 -0.3652D+04 0.5074D+01 -0.1277D+00 0.000D+00 0.3001D+01 0.000D+00 0.000D+00
   0.19966D+05 -0.5356D+02 0.1121D+01 0.2881D+04 -0.2677D+02 0.2540D+00 0.000D+00 0.3544D+01 0.000D+00 0.000D+00
   -0.2861D+04 0.1314D+02 -0.2426D+00 -0.1080D+04 0.4849D+02 -0.3712D+00 0.000D+00 -0.7199D+01 0.000D+00 0.000D+00
   0.6583D+04 -0.1932D+02 0.3841D+00 -0.3883D+04 -0.1293D+02 0.10825D-01 0.000D+00 0.7207D+01 0.000D+00 0.000D+00
   -0.2212D+04 -0.1228D+02 0.1229D+00 -0.1647D+04 -0.5130D+01 0.20187D-01 0.000D+00 0.6186D+00 0.000D+00 0.000D+00
   0.6321D+04 -0.2717D+02 0.2049D+00 -0.1045D+04 -0.1559D+02 0.64588D-01 0.000D+00 0.1076D+01 0.000D+00 0.000D+00
   0.13964D+05 -0.1724D+02 0.35851D-01 0.5620D+03 -0.2548D+02 0.1072D+00 0.000D+00 0.2821D+01 0.000D+00 0.000D+00
   0.2382D+04 -0.2008D+02 0.3605D+00 0.9026D+03 -0.1623D+01 0.77575D-01 0.000D+00 -0.7866D+00 0.000D+00 0.000D+00
   -0.3037D+03 0.2624D+01 -0.1208D+00 0.1129D+04 0.4399D+01 -0.27240D-01 0.000D+00 -0.1111D+00 0.000D+00 0.000D+00
   0.5428D+03 0.5789D+00 0.1194D+00 -0.1258D+04 -0.6993D+01 0.29297D-01 0.000D+00 0.1509D+01 0.000D+00 0.000D+00
   -0.5271D+03 -0.3601D+02 0.3072D+00 -0.1267D+04 0.7583D+01 -0.65626D-02 0.000D+00 -0.3659D+00 0.000D+00 0.000D+00
   0.2658D+04 0.3812D+01 -0.37101D-01 -0.4911D+02 -0.4347D+01 -0.84969D-02 0.000D+00 0.8635D+00 0.000D+00 0.000D+00
   0.25341D+05 -0.3645D+02 0.4514D+00 0.4360D+04 -0.1313D+03 0.8394D+00 0.000D+00 0.7433D+01 0.000D+00 0.000D+00
   0.6538D+04 -0.2856D+02 0.3244D+00 0.3790D+04 0.9071D+02 -0.3495D+00 0.000D+00 -0.1536D+02 0.000D+00 0.000D+00
   0.42048D+05 -0.5943D+02 0.7558D+00 0.2501D+04 -0.1739D+02 0.1113D+00 0.000D+00 0.4570D+01 0.000D+00 0.000D+00
   0.2106D+03 -0.3951D+02 0.5076D+00 -0.4704D+03 -0.1875D+02 0.1395D+00 0.000D+00 -0.2771D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.1251D+01 0.000D+00 0.000D+00
   0.9942D+03 0.1357D+02 -0.21971D-01 0.8284D+03 0.1290D+02 -0.36967D-01 0.000D+00 -0.5031D+00 0.000D+00 0.000D+00
   0.7692D+03 0.1060D+02 -0.92043D-01 0.810D+03 0.1907D+02 -0.81012D-01 0.000D+00 -0.4524D+00 0.000D+00 0.000D+00
   0.42702D+05 -0.1207D+03 0.1940D+01 -0.3077D+04 0.3590D+02 -0.2467D+00 0.000D+00 -0.1592D+01 0.000D+00 0.000D+00
   -0.76982D+05 0.1406D+03 -0.2796D+01 -0.3483D+03 -0.3856D+02 0.1981D+00 0.000D+00 0.1956D+01 0.000D+00 0.000D+00
   -0.2888D+03 -0.9428D+00 0.23831D-01 -0.1499D+04 0.9758D+00 -0.41943D-01 0.000D+00 -0.5981D+01 0.000D+00 0.000D+00
   -0.2237D+04 0.8455D+01 -0.1565D+00 -0.6578D+04 0.4950D+02 -0.4980D+00 0.000D+00 -0.1088D+02 0.000D+00 0.000D+00
   -0.16942D+05 0.9443D+02 -0.1144D+01 -0.6089D+02 0.2221D+00 -0.11955D-01 0.000D+00 -0.1121D+01 0.000D+00 0.000D+00
   -0.12513D+05 0.6802D+02 -0.6821D+00 -0.2937D+02 0.4639D+00 -0.99611D-02 0.000D+00 0.1532D+00 0.000D+00 0.000D+00
   0.5748D+04 -0.3578D+02 0.2067D+00 -0.3931D+02 -0.6830D+00 0.78189D-02 0.000D+00 -0.4254D+00 0.000D+00 0.000D+00
   -0.14657D+05 0.2168D+03 -0.6615D+00 0.1234D+03 0.9043D+01 -0.87434D-01 0.000D+00 -0.7886D+00 0.000D+00 0.000D+00
   -0.4089D+04 -0.2581D+03 -0.1059D+01 0.3303D+02 -0.2040D+01 0.23536D-01 0.000D+00 -0.1053D+00 0.000D+00 0.000D+00
   0.7940D+04 0.309D+03 0.1175D+01 0.6104D+02 0.2311D+01 -0.28729D-01 0.000D+00 -0.2007D+01 0.000D+00 0.000D+00
   0.9582D+04 0.3730D+02 -0.31126D-01 0.1409D+03 0.2627D+01 -0.18542D-01 0.000D+00 0.1886D+00 0.000D+00 0.000D+00
   0.9474D+04 0.4140D+02 -0.50827D-01 0.1563D+03 0.3098D+01 -0.22171D-01 0.000D+00 0.92049D-02 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -.1707D+02 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.3783D+02 0.000D+00 0.000D+00
   0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   -0.800D+06 -0.608D+05 -0.1060D+04 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.160D+08 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 0.000D+00 0.000D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 -0.800D+06 -0.608D+05 -0.106D+04 0.000D+00 0.000D+00 0.000D+00 -0.160D+08
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.2668D+00 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.100D+01 -0.1033D+01 0.000D+00 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.200D+02 0.000D+00
   0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 -0.200D+02
   0.44247D-04 0.43403D-04 0.49713D-04 0.45556D-04 -0.41311D-05
0.79201D-05 0.72496D-05 -0.67385D-04 -0.18236D-03 0.20657D-04
0.13194D-03 -0.15849D-03 -0.67655D-04 -0.87358D-05 -0.98119D-04
0.31119D-04 -0.57479D-04 0.31600D-03 -0.57750D-03 0.710D-03
-0.96843D-04 0.29934D-04 0.54014D-03 -0.47620D-03 -0.41630D-05
-0.21609D-03 -0.10541D-03 -0.31883D-04 -0.15062D-03 -0.27714D-03
-0.24361D-03 0.27990D-04 -0.16592D-03 0.12748D-04 -0.20762D-04
-0.12546D-03 -0.44360D-04 -0.10147D-04 0.15343D-03 0.21956D-04
-0.29386D-04 0.65513D-04 0.61813D-04 0.19995D-04 0.89674D-05 0.000D+00
0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00 0.000D+00
0.000D+00 0.000D+00
0.3592D+02 -0.1246D+02 -0.5332D+00 -0.5659D+00 -0.9664D+00 0.1275D+02
-0.2145D+02 0.6822D+01 0.3388D+02 0.170D+02 -0.1380D+00 -0.8803D+00
0.5465D+01 -0.1614D+01 0.5518D+02 0.3010D+02 -0.4878D+01 0.1436D+02
0.6254D+02 0.5518D+02 -0.1388D+03 -0.1044D+03 0.6831D+01 -0.1178D+02
-0.5504D+02 -0.3066D+02 0.1402D+01 -0.3033D+02 0.4869D+01 -0.7428D+02
0.7414D+02 0.1630D+02 0.3118D+01 0.8728D+01 -0.7453D+02 0.1460D+01
-0.3334D+01 -0.7367D+01 -0.1032D+01 0.2867D+01 0.6583D+01 -0.1361D+01
0.1350D+01 0.1071D+02 -0.2591D+02 0.4852D+02 -0.7932D+01 0.79915D-01
-2.5618D+04 -0.1674D+03 0.2213D+00 0.000D+00 0.1880D+01 0.000D+00
0.000D+00










"""

RAW_DATA["BB02105.dat"] = """\
 .998D+00  .670D-01  .000D+00  .000D+00
-.670D-01  .998D+00  .000D+00  .000D+00
 .000D+00  .000D+00  .998D+00  .153D+00
 .000D+00  .000D+00 -.153D+00  .998D+00
 .330D-02  .200D-01
 .100D+00 -.700D-03
 .400D-01  .730D-02
-.280D-02  .100D+00
"""

RAW_DATA["BB02106.dat"] = """\
 .98475D+00 -.79903D-01  .90540D-03 -.10765D-02
 .41588D-01  .99899D+00 -.35855D-01  .12684D-01
-.54662D+00  .44916D-01 -.32991D+00  .19318D+00
 .26624D+01 -.10045D+00 -.92455D+00 -.26325D+00
 .37112D-02  .73610D-03
-.87051D-01  .93411D-05
-.119844D+01 -.41378D-03
-.31927D+01 .92535D-03
"""

RAW_DATA["BB02107.dat"] = """\
-.6000D+00 -.2200D+01 -.3600D+01 -.5400018D+01
 .1000D+01  .6000D+00  .8000D+00  .3399982D+01
 .0000D+00  .1000D+01  .1800D+01  .3799982D+01
 .0000D+00  .0000D+00  .0000D+00 -.999982D+00
 .1000D+01 -.1000D+01 -.1000D+01 -.1000D+01
 .0000D+00  .1000D+01 -.1000D+01 -.1000D+01
 .0000D+00  .0000D+00  .1000D+01 -.1000D+01
 .0000D+00  .0000D+00  .0000D+00  .1000D+01
"""

RAW_DATA["BB02108.dat"] = """\
 .95407D+00  .19643D-01  .35970D-02  .67300D-03  .19000D-03
 .40849D+00  .41317D+00  .16084D+00  .44679D-01  .11971D-01
 .12217D+00  .26326D+00  .36149D+00  .15930D+00  .12383D+00
 .41118D-01  .12858D+00  .27209D+00  .21442D+00  .40976D+00
 .13050D-02  .58080D-02  .18750D-01  .36162D-01  .94280D+00
 .43400D-03 -.12200D-03
 .26606D-01 -.10453D-01
 .37530D-01 -.55100D-01
 .36076D-01 -.66000D-01
 .46170D-02 -.91480D-02
"""

RAW_DATA["BB02110.dat"] = """\
   8.701D-1   1.350D-1   1.159D-2   5.014D-4  -3.722D-2   3.484D-4
0.000D0   4.242D-3   7.249D-3
   7.655D-2   8.974D-1   1.272D-2   5.504D-4  -4.016D-2   3.743D-4
0.000D0   4.530D-3   7.499D-3
  -1.272D-1   3.575D-1   8.170D-1   1.455D-3  -1.028D-1   9.870D-4
0.000D0   1.185D-2   1.872D-2
  -3.635D-1   6.339D-1   7.491D-2   7.966D-1  -2.735D-1   2.653D-3
0.000D0   3.172D-2   4.882D-2
  -9.600D-1   1.6459D0  -1.289D-1  -5.597D-3   7.142D-2   7.108D-3
0.000D0   8.452D-2   1.259D-1
  -6.644D-1   1.1296D-1  -8.889D-2  -3.854D-3   8.447D-2   1.360D-2
0.000D0   1.443D-1   1.016D-1
  -4.102D-1   6.930D-1  -5.471D-2  -2.371D-3   6.649D-2   1.249D-2
1.063D-4   9.997D-2   6.967D-2
  -1.799D-1   3.017D-1  -2.393D-2  -1.035D-3   6.059D-2   2.216D-2
0.000D0   2.139D-1   3.554D-2
  -3.451D-1   5.804D-1  -4.596D-2  -1.989D-3   1.056D-1   1.986D-2
0.000D0   2.191D-1   2.152D-1
   4.760D-4  -5.701D-5  -8.368D-3
   8.790D-5  -4.773D-4  -2.730D-4
   1.482D-4  -1.312D-3   8.876D-4
   3.892D-4  -3.513D-3   2.480D-3
   1.034D-3  -9.275D-3   6.680D-3
   7.203D-4  -6.159D-3   3.834D-3
   4.454D-4  -3.683D-3   2.029D-3
   1.971D-4  -1.554D-3   6.937D-4
   3.773D-4  -3.028D-3   1.469D-3
"""

RAW_DATA["BB02111.dat"] = """\
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.1000D+01 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .1000D+01 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .1000D+01 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .1000D+01 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .2220D+00 .7780D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .4000D+00 .0000D+00 .6000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .1372D+01 -.470000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .1000D+01 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 -.1500D+02 .0000D+00 .0000D+00 .0000D+00 .1000D+01 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 -.7000D+01 .5357D+01 .3943D+01 .0000D+00 .1000D+01
.1000D+01 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0980D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
.0000D+00 .0000D+00
"""

RAW_DATA["BB02113.dat"] = """\
.0000D+00 -.4607D+00 .0000D+00 .0045D+00 .0000D+00 .1304D+00 .0000D+00 .0731D+00 .0000D+00 .0608D+00 .0000D+00 .0178D+00 .0000D+00 .0067D+00 .0000D+00 -.0090D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.1000D+01 .14269D+01 .0000D+00 .0034D+00 .0000D+00 -.1702D+00 .0000D+00 -.0728D+00 .0000D+00 -.0527D+00 .0000D+00 -.0595D+00 .0000D+00 .0011D+00 .0000D+00 .0065D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0179D+00 .0000D+00 -.1242D+00 .0000D+00 -.1065D+00 .0000D+00 -.0351D+00 .0000D+00 -.0603D+00 .0000D+00 -.0939D+00 .0000D+00 .0004D+00 .0000D+00 .0693D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.0090D+00 .1000D+01 .10126D+01 .0000D+00 .2113D+00 .0000D+00 .0411D+00 .0000D+00 .0543D+00 .0000D+00 .0521D+00 .0000D+00 .0013D+00 .0000D+00 -.0728D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0406D+00 .0000D+00 -.2096D+00 .0000D+00 -.0777D+00 .0000D+00 .0492D+00 .0000D+00 -.0334D+00 .0000D+00 -.0421D+00 .0000D+00 -.0082D+00 .0000D+00 -.1448D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.0431D+00 .0000D+00 .1458D+00 .1000D+01 .11320D+01 .0000D+00 -.0392D+00 .0000D+00 .0343D+00 .0000D+00 .0290D+00 .0000D+00 .0002D+00 .0000D+00 .1535D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .1253D+00 .0000D+00 .1610D+00 .0000D+00 .0953D+00 .0000D+00 -.6278D+00 .0000D+00 -.0066D+00 .0000D+00 .0144D+00 .0000D+00 .0047D+00 .0000D+00 .1116D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.1222D+00 .0000D+00 -.2340D+00 .0000D+00 -.0159D+00 .1000D+01 .15797D+01 .0000D+00 .0551D+00 .0000D+00 -.0192D+00 .0000D+00 -.0004D+00 .0000D+00 -.1173D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0086D+00 .0000D+00 -.1020D+00 .0000D+00 -.1038D+00 .0000D+00 .0057D+00 .0000D+00 .1812D+00 .0000D+00 -.0301D+00 .0000D+00 .0048D+00 .0000D+00 -.0517D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.0094D+00 .0000D+00 .1284D+00 .0000D+00 .0851D+00 .0000D+00 -.0079D+00 .1000D+01 .7771D+00 .0000D+00 .0253D+00 .0000D+00 .0081D+00 .0000D+00 .0529D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0095D+00 .0000D+00 -.0669D+00 .0000D+00 -.0342D+00 .0000D+00 .0658D+00 .0000D+00 -.0341D+00 .0000D+00 .2095D+00 .0000D+00 .0107D+00 .0000D+00 .0923D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0237D+00 .0000D+00 .0813D+00 .0000D+00 .0268D+00 .0000D+00 -.0848D+00 .0000D+00 .0164D+00 .1000D+01 .6173D+00 .0000D+00 -.0138D+00 .0000D+00 -.0945D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0189D+00 .0000D+00 -.3275D+00 .0000D+00 -.1496D+00 .0000D+00 .0689D+00 .0000D+00 -.1201D+00 .0000D+00 .1359D+00 .0000D+00 .3119D+00 .0000D+00 -.0085D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.0059D+00 .0000D+00 .2417D+00 .0000D+00 .1944D+00 .0000D+00 -.0739D+00 .0000D+00 .3157D+00 .0000D+00 .1776D+00 .1000D+01 .3995D+00 .0000D+00 .0516D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 -.0373D+00 .0000D+00 .0986D+00 .0000D+00 -.1332D+00 .0000D+00 .0657D+00 .0000D+00 -.0546D+00 .0000D+00 .0440D+00 .0000D+00 -.0111D+00 .0000D+00 -.0391D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0610D+00 .0000D+00 -.0931D+00 .0000D+00 .1297D+00 .0000D+00 -.0714D+00 .0000D+00 .0254D+00 .0000D+00 -.0848D+00 .0000D+00 .0055D+00 .1000D+01 0.10233D+01 .0000D+00 .0000D+00 .0000D+00 .0000D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 -.1228D+00 .0000D+00 .20351D+01
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .1000D+01  .8965D+00 .0000D+00 .30747D+01
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 -.0041D+00 .0000D+00 .2600D+00
.0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00 .0000D+00  .0042D+00 .1000D+01 .1704D+00

 -.0026D+00  .1205D+00 -.0022D+00 -.0603D+00  .0091D+00 -.0362D+00
  .0010D+00 -.0096D+00  .0038D+00 -.0378D+00  .0004D+00  .0019D+00
 -.0025D+00  .0800D+00 -.0014D+00 -.0647D+00  .0188D+00  .0001D+00
 -.0011D+00  .0399D+00  .0034D+00 -.0165D+00  .0057D+00  .0087D+00
 -.0014D+00  .0547D+00 -.0205D+00 -.0001D+00  .0070D+00 -.0005D+00
 -.0004D+00  .0105D+00  .0056D+00 -.0131D+00 -.0014D+00  .0023D+00
 -.0086D+00  .0656D+00  .0191D+00 -.0307D+00 -.0617D+00  .0095D+00
 -.0101D+00  .2088D+00 -.0095D+00 -.0300D+00  .0038D+00  .0086D+00
 -.0033D+00 -.0021D+00 -.0294D+00 -.0086D+00  .0035D+00 -.0007D+00
  .0013D+00  .0050D+00  .0187D+00 -.0022D+00 -.0013D+00  .0002D+00
  .0081D+00  .0446D+00 -.0092D+00  .0964D+00  .0258D+00 -.0081D+00
  .0244D+00  .1400D+00  .0039D+00 -.5574D+00 -.0419D+00  .0152D+00
  .0147D+00 -.1752D+00 -.0013D+00 -.12201D+01 -.0057D+00 -.0014D+00
  .0103D+00  .2547D+00  .0006D+00 .19353D+01 -.0402D+00  .0117D+00
  .0008D+00  .1287D+00  .0077D+00 -.1102D+00  .0106D+00  .0075D+00
  .0006D+00  .0210D+00  .0002D+00  .0126D+00  .0066D+00  .0004D+00
  .0000D+00  .0901D+00 -.0152D+00  .0000D+00 -.2026D+00  .0000D+00
  .0000D+00  .0810D+00  .0026D+00  .0000D+00 -.0255D+00  .0000D+00
  .0000D+00  .0544D+00  .0011D+00  .0000D+00 -.0037D+00  .0000D+00
  .0000D+00 -.0668D+00 -.0035D+00  .0000D+00  .0039D+00  .0000D+00

.000D+00 .100D+01 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00
.000D+00 .000D+00 .000D+00 .100D+01 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00
.000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .100D+01 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00
.000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .100D+01 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00
.000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .100D+01 .000D+00 .000D+00 .000D+00 .000D+00
.000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .000D+00 .100D+01 .000D+00 .000D+00
.200D+01
.100D+01
.300D+01
.300D+01
.400D+01
.100D+01
.100D+00
.100D+00
.100D+02
.100D+00
.100D+02
.100D+01




"""



if __name__ == "__main__":
    main()
