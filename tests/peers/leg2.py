"""make bench's Python peers: the 2-segment swing leg of tests/bench.c (`swing_leg2_*`) with
numpy (a fixed-step RK4 at dt = 5e-4 s, the library's scheme) and with scipy's solve_ivp (RK45,
rtol 1e-10, atol 1e-12), one simulated second per run.

The right-hand side is the shank's equation with the hip and the thigh prescribed, written
with numpy vectors as a numpy user would: with d1 the knee in the thigh's frame turned by the
thigh angle, r2 the shank's centre of mass turned by the shank angle, the knee's acceleration
a_k = a_hip + thdd perp(d1) - thd^2 d1 + g z, and the shank's angular acceleration
-m2 perp(r2) . a_k / (I2 + m2 |r2|^2). Absolute angles, counter-clockwise positive, as the
library's.

usage: python3 leg2.py numpy|scipy RUNS
prints: us_per_simulated_s (the least of RUNS runs), then the final shank angle and rate."""
import sys
import time

import numpy as np

W = 2.0 * np.pi            # 1 Hz: a stride
M2, I2, G = 2.0, 0.05, 9.81
D1 = np.array([0.0, -0.4])  # the knee in the thigh's frame, m
C2 = np.array([0.0, -0.2])  # the shank's centre of mass in its frame, m


def rot(v, a):
    c, s = np.cos(a), np.sin(a)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def perp(v):
    return np.array([-v[1], v[0]])


def rhs(t, y):
    s2 = np.sin(2.0 * W * t)
    a_hip = np.array([-0.04 * W * W * s2, -0.08 * W * W * s2])
    th = 0.4 * np.sin(W * t)
    thd = 0.4 * W * np.cos(W * t)
    thdd = -0.4 * W * W * np.sin(W * t)
    d1 = rot(D1, th)
    r2 = rot(C2, y[0])
    ak = a_hip + thdd * perp(d1) - thd * thd * d1 + np.array([0.0, G])
    return np.array([y[1], -M2 * perp(r2).dot(ak) / (I2 + M2 * r2.dot(r2))])


def run_numpy():
    y, h = np.array([0.1, 0.0]), 5e-4
    for i in range(2000):
        t = h * i
        k1 = rhs(t, y)
        k2 = rhs(t + 0.5 * h, y + 0.5 * h * k1)
        k3 = rhs(t + 0.5 * h, y + 0.5 * h * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return y


def run_scipy():
    from scipy.integrate import solve_ivp
    sol = solve_ivp(rhs, (0.0, 1.0), [0.1, 0.0], method="RK45", rtol=1e-10, atol=1e-12)
    return sol.y[:, -1]


def main():
    which = sys.argv[1] if len(sys.argv) > 1 else "numpy"
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    run = run_numpy if which == "numpy" else run_scipy
    run()  # imports and first-call costs out of the timing
    times = []
    for _ in range(runs):
        s = time.perf_counter()
        y = run()
        times.append(time.perf_counter() - s)
    print("us_per_simulated_s = %.0f" % (1e6 * min(times)))  # the least: see tests/bench.sh
    print("%.17g %.17g" % (y[0], y[1]))


if __name__ == "__main__":
    main()
