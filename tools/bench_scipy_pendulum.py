"""scipy baseline for benches/simulate.rs: study 3's rotary pendulum in closed loop.

Same problem as the Rust bench: 10 s at 1 kHz (10 000 sample intervals), x0 = [0, 0.05, 0, 0],
ZOH per interval, PID on alpha (study gains x 0.3) plus the study's theta PID, both backward
Euler with derivative filter Tf = Td/10, summed into Vm; each interval integrated by
solve_ivp(method="RK45", rtol=1e-8, atol=1e-10). Prints wall time and rhs evaluations.

Run: python tools/bench_scipy_pendulum.py
"""
import math
import time

import scipy
from scipy.integrate import solve_ivp

BEQ, G, JEQ, JM, KG, KM, KT = 0.004, 9.81, 0.0035842, 3.87e-7, 70.0, 0.00767, 0.00767
L, M, R, RM, ETA_G, ETA_M = 0.1675, 0.125, 0.215, 2.6, 0.9, 0.69
A = JEQ + M * R * R + ETA_G * KG * KG * JM
B = R * M * L
C = 4.0 / 3.0 * M * L * L
D = M * G * L
E = BEQ + ETA_M * ETA_G * KT * KG * KG * KM / RM
F = ETA_M * ETA_G * KT * KG / RM
TS, DURATION, RTOL, ATOL = 1e-3, 10.0, 1e-8, 1e-10


def rhs(_t, x, vm):
    sa, ca = math.sin(x[1]), math.cos(x[1])
    r1 = -B * sa * x[3] * x[3] - E * x[2] + F * vm
    r2 = D * sa
    det = A * C - B * B * ca * ca
    return [x[2], x[3], (C * r1 + B * ca * r2) / det, (B * ca * r1 + A * r2) / det]


class Pid:
    """kendali's Pid: parallel form, backward Euler, Tf = (Kd/Kp)/10, no kick on sample 0."""

    def __init__(self, kp, ki, kd):
        self.kp, self.ki, self.kd = kp, ki, kd
        self.tf = (kd / kp) / 10.0
        self.i = self.d = 0.0
        self.prev = None

    def update(self, r, y, h):
        e = r - y
        if self.prev is None:
            self.prev = e
        self.d = (self.tf * self.d + self.kd * (e - self.prev)) / (self.tf + h)
        self.i += self.ki * h * e
        self.prev = e
        return self.kp * e + self.i + self.d


def run():
    alpha = Pid(0.3 * 4193.5499, 0.3 * 3673.0978, 0.3 * 332.4668)
    theta = Pid(-221.2142, -151.3717, -80.8205)
    x = [0.0, 0.05, 0.0, 0.0]
    nfev = 0
    n = round(DURATION / TS)
    for k in range(n):
        vm = alpha.update(0.0, x[1], TS) + theta.update(0.0, x[0], TS)
        t = k * TS
        sol = solve_ivp(rhs, (t, t + TS), x, method="RK45", rtol=RTOL, atol=ATOL, args=(vm,))
        nfev += sol.nfev
        x = list(sol.y[:, -1])
    return x, nfev


if __name__ == "__main__":
    start = time.perf_counter()
    x, nfev = run()
    elapsed = time.perf_counter() - start
    print(f"scipy {scipy.__version__} solve_ivp RK45 rtol {RTOL} atol {ATOL}, 10 000 intervals of {TS} s:")
    print(f"  time {elapsed:.3f} s, nfev {nfev}, alpha(10 s) = {x[1]:.6e}")
