"""Time python-control on benches/tuning.rs's work: 200 PID designs (same seeded gains) on
study 4's DC motor, each: C(s) with derivative filter, feedback(C*G), step_response on the
same 2 001-sample grid t in [0, 5], step_info.

Run: python tools/bench_pythoncontrol_sweep.py
Prints the best of 3 repetitions as time per design.
"""
import time

import control
import numpy as np

MASK = (1 << 64) - 1


def designs():
    state = 0x2545F4914F6CDD1D
    out = []
    def nxt():
        nonlocal state
        state = (state * 6364136223846793005 + 1442695040888963407) & MASK
        return 0.5 + (state >> 11) / float(1 << 53)
    for _ in range(200):
        kp, ki, kd = 10.27 * nxt(), 36.95 * nxt(), 0.714 * nxt()
        out.append((kp, ki, kd, kd / (10.0 * kp)))
    return out


g = control.tf([0.01], [0.005, 0.06, 0.1001])
t = np.linspace(0.0, 5.0, 2001)
ds = designs()
best = float("inf")
for _ in range(3):
    t0 = time.perf_counter()
    for kp, ki, kd, tf in ds:
        c = control.tf([kp * tf + kd, kp + ki * tf, ki], [tf, 1.0, 0.0])
        cl = control.feedback(c * g, 1)
        resp = control.step_response(cl, t)
        control.step_info(resp.y[0, 0], resp.t)
    best = min(best, (time.perf_counter() - t0) / len(ds))
print(f"python-control {control.__version__}: {best * 1e3:.3f} ms per design")
