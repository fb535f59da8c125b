"""Time scipy's solve_continuous_are (and python-control's lqr) on the LQR problem of
benches/design.rs: the same fixed 10-state, 2-input plant (the bench's LCG reproduced here),
Q = I, R = I.

Run from the repository root with one BLAS thread, interleaved with the Rust bench:

    OPENBLAS_NUM_THREADS=1 <python> tools/bench_scipy_care.py

(python from tools/reference-env.sh, pinned in tools/requirements.txt: python-control 0.10.2, scipy 1.17.1).
Prints the median over 7 repeats of 2000 calls, in microseconds per call.
"""
import os
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import timeit
import numpy as np
import scipy.linalg as sl
import control

def problem():
    n, m = 10, 2
    state = 0x2545F4914F6CDD1D
    mask = (1 << 64) - 1
    vals = []
    for _ in range(n * n + n * m):
        state = (state * 6364136223846793005 + 1442695040888963407) & mask
        vals.append(((state >> 11) / float(1 << 53)) * 2.0 - 1.0)
    # nalgebra's from_fn fills column by column
    a = np.array(vals[: n * n]).reshape(n, n, order="F")
    b = np.array(vals[n * n:]).reshape(n, m, order="F")
    return a, b, np.eye(n), np.eye(m)

a, b, q, r = problem()
x = sl.solve_continuous_are(a, b, q, r)
print(f"X[0,0] = {x[0, 0]:.15e}, X[9,9] = {x[9, 9]:.15e}")
print("residual", np.linalg.norm(a.T @ x + x @ a - x @ b @ np.linalg.solve(r, b.T) @ x + q))
for name, fn in [("scipy solve_continuous_are", lambda: sl.solve_continuous_are(a, b, q, r)),
                 ("python-control lqr", lambda: control.lqr(a, b, q, r))]:
    times = timeit.repeat(fn, number=2000, repeat=7)
    print(f"{name}: {np.median(times) / 2000 * 1e6:.1f} us per call")
