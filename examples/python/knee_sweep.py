"""knee_sweep.py - the swing leg and three knee laws from Python, swept over cadence.

A worked example of the Python package (python/walkmech over build/libwalkmech.so): the
library's swing leg (a prescribed thigh, the shank and foot of Timmers' Table A-1 swinging on
the knee) with the thigh following Winter's (1991) natural-cadence hip angle, time-scaled to
each cadence of a numpy sweep (80 to 130 steps/min), the swing from Winter's toe-off to the
next heel contact. Three knees of the library's knee interface: the All-Terrain knee (11 kN/m
extension assist), the 3R60's reduced swing knee, and the test platform's spring knee, each
with Timmers' Table A-2 extension limit (1 deg). The loop is the firmware's: the C stepper
advances 1 ms at a time (RK4 inside, 0.1 ms steps) and the knee's discrete state is updated
between calls (wm_swing_leg_update).

Our assumptions: Winter's natural cadence is 105 steps/min; time-scaling his thigh path to
another cadence is ours (his slow and fast groups also change the path's shape); the hip point
is fixed at 0.9 m.

Usage: python3 examples/python/knee_sweep.py [out.png] [--quick]
       (needs python3-numpy; the figure needs python3-matplotlib)
Ends with summary lines `name = value unit`.
"""
import ctypes
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import walkmech  # noqa: E402

wm = walkmech.load()
ROOT = os.path.join(HERE, "..", "..")
NATURAL_CADENCE = 105.0  # steps/min, Winter's natural group (our assumption, see above)


def winter_natural():
    path = os.path.join(ROOT, "data", "winter1991_natural_2pct.csv")
    lines = [l for l in open(path) if not l.startswith("#")]
    header = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in l.split(",")] for l in lines[1:] if l.strip()])
    column = {name: rows[:, i] for i, name in enumerate(header)}
    return (column["hip_angle_deg_avg"], column["knee_angle_deg_avg"],
            column["grf_vertical_N_per_kg_avg"])


def fit(samples_deg, period):
    """8-harmonic Fourier series of one period of 2 %-samples (the last repeats the first)."""
    y = np.ascontiguousarray(np.radians(samples_deg[:50]), dtype=np.float64)
    out = wm.wm_fourier_t()
    wm.check(wm.wm_fourier_fit(wm.pointer(y), 50, period, 8, out))
    return out


def make_knee(kind):
    knee = wm.wm_knee_default(kind)
    knee.stop = wm.wm_limit_preset_get(wm.WM_LIMIT_SEED004_KNEE_FLEXION)
    knee.stop.k, knee.stop.c = 1000.0, 5.0  # a firm extension stop (our assumption)
    wm.check(wm.wm_knee_check(knee))
    return knee


def swing(knee, cadence, hip, knee_ref, fz):
    """The swing from toe-off to heel contact: times (s from toe-off) and knee flexion (deg)."""
    period = 120.0 / cadence
    leg = wm.wm_swing_leg_default()
    leg.thigh = fit(hip, period)
    knee_fit = fit(knee_ref, period)
    leg.hip_z.n, leg.hip_z.a0 = 0, 0.9
    wm.check(wm.wm_swing_leg_check(leg))
    sim = wm.wm_swing_sim(model=ctypes.pointer(leg), knee=ctypes.pointer(knee),
                          knee_state=wm.wm_knee_state_init())
    toe_offs = (ctypes.c_int * 4)()
    fz_r = wm.reals(fz)
    if wm.wm_gait_toe_offs(fz_r, len(fz), 0.5, toe_offs, 4) < 1:
        raise RuntimeError("no toe-off in Winter's force")
    t = wm.real_type(period * toe_offs[0] / 50.0)
    thigh_rate, knee_rate = wm.real_type(), wm.real_type()
    thigh = wm.wm_fourier_eval(leg.thigh, t.value, ctypes.byref(thigh_rate), None)
    kappa = wm.wm_fourier_eval(knee_fit, t.value, ctypes.byref(knee_rate), None)
    y = wm.reals([thigh - kappa, thigh_rate.value - knee_rate.value])  # shank = thigh - knee
    work = wm.reals(wm.WM_RK4_WORK_LEN(2))
    out = wm.wm_swing_out()
    times, flexion = [], []
    t0, t_end, control = t.value, period, 1e-3
    while t.value < t_end - 1e-12:
        goal = min(t.value + control, t_end)
        wm.check(wm.wm_swing_leg_advance(sim, ctypes.byref(t), goal, 1e-4, y, work))
        wm.wm_swing_leg_update(sim, t.value, y)
        wm.check(wm.wm_swing_leg_eval(sim, t.value, y, None, out))
        times.append(t.value - t0)
        flexion.append(np.degrees(out.kappa))
    return np.array(times), np.array(flexion)


def main():
    import argparse
    ap = argparse.ArgumentParser(description="the swing leg and three knee laws swept over cadence")
    ap.add_argument("out_png", nargs="?", default=None, help="the figure (needs python3-matplotlib)")
    ap.add_argument("--quick", action="store_true", help="a short sweep, for make test")
    a = ap.parse_args()
    quick, png = a.quick, a.out_png
    hip, knee_ref, fz = winter_natural()
    knees = [("All-Terrain knee", wm.WM_KNEE_ATK), ("3R60 swing", wm.WM_KNEE_3R60),
             ("spring knee", wm.WM_KNEE_SPRING)]
    cadences = np.linspace(80.0, 130.0, 3 if quick else 11)
    peaks = {name: [] for name, _ in knees}
    natural = {}
    for name, kind in knees:
        knee = make_knee(kind)
        for c in cadences:
            t, k = swing(knee, c, hip, knee_ref, fz)
            peaks[name].append(k.max())
            print("%-17s cadence %5.1f steps/min: peak swing flexion %6.2f deg" % (name, c, k.max()))
        natural[name] = swing(knee, NATURAL_CADENCE, hip, knee_ref, fz)
    if png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
        period = 120.0 / NATURAL_CADENCE
        pct = np.arange(51) * 2.0
        t_to = natural[knees[0][0]][0]
        for name, _ in knees:
            t, k = natural[name]
            a.plot(t, k, label=name)
        start = pct[np.argmax(fz < 0.5)]  # Winter's toe-off, as the simulation finds it
        ref_t = (pct - start) / 100.0 * period
        keep = ref_t >= 0
        a.plot(ref_t[keep], knee_ref[keep], "ko", ms=3, label="Winter 1991, natural")
        a.set_xlabel("time from toe-off (s)")
        a.set_ylabel("knee flexion (deg)")
        a.set_title("swing at %.0f steps/min" % NATURAL_CADENCE)
        a.set_xlim(0, t_to[-1])
        a.legend()
        for name, _ in knees:
            b.plot(cadences, peaks[name], "o-", label=name)
        b.axhline(knee_ref.max(), color="k", ls="--", lw=1, label="Winter's peak, natural")
        b.set_xlabel("cadence (steps/min)")
        b.set_ylabel("peak swing flexion (deg)")
        b.set_title("peak flexion over cadence")
        b.legend()
        fig.tight_layout()
        fig.savefig(png, dpi=110)
        print("wrote %s" % png)
    for name, kind in knees:
        key = {wm.WM_KNEE_ATK: "atk", wm.WM_KNEE_3R60: "r3r60", wm.WM_KNEE_SPRING: "spring"}[kind]
        print("peak_flexion_natural_%s_deg = %.2f deg" % (key, natural[name][1].max()))
        print("peak_flexion_spread_%s_deg = %.2f deg" % (key, max(peaks[name]) - min(peaks[name])))
    print("library = %s %s" % (wm.version, wm.real))


if __name__ == "__main__":
    main()
