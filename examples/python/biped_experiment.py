"""biped_experiment.py - the Toronto MHSc thesis's experiment on the library's biped.

The thesis (chs 6-7) drives a seven-segment biped through the swing phase of the prosthetic
(right) leg, toe-off to heel contact, with a PD torque generator at every joint and one on the
HAT (eq 4), finds the generators' gains by forward-dynamic optimisation of eq 5, then replaces
the prosthetic knee's generator by the passive All-Terrain knee and compares its swing with
the measured knee (Table 7-1: RMSE 1.42, 2.85, 8.75, 37 deg at 0.5, 1, 1.5, 2 m/s). Here:
  1. references: Winter's (1991) hip, knee and ankle angles at slow, natural and fast cadence
     (data/, the HAT upright), the left leg half a stride later, 8-harmonic Fourier fits;
  2. the biped starts at the right leg's toe-off (Winter's vertical force falling to 0.5 N/kg)
     on the references, the left foot standing still on the ground;
  3. CMA-ES (python3-cmaes, walkmech.optimize) finds log10 kp of the seven generators (kd
     critically damped for each generator's inertia, our choice) minimising eq 5 with every
     joint driven: the joints' RMSE, beside the thesis's Table 6-3 (below 0.3 deg);
  4. the All-Terrain knee (11 kN/m) replaces the right knee's generator: the knee RMSE against
     Winter per cadence, beside Table 7-1;
  5. CMA-ES tunes the All-Terrain knee (its friction's scale and the extension assist's rate)
     per cadence with the spring inside the 8-14 kN/m the thesis tested (Table 5-1), again
     with the spring free (10 N/m to 100 kN/m), and once for all three cadences together
     (inside 8-14 kN/m);
  6. the hip-position-controlled model (sec 7.1, Table 7-2): the hips driven on Winter's (2009,
     App. A) measured hip motion, the generators' gains found again, the knee at 11 kN/m.
The biped is the thesis's (wm_biped_toronto: Table 6-1's segments, the prosthetic shank and
foot on the right). Winter's cadences (87, 105, 123 steps/min, our assumption for his slow,
natural and fast) are paired with the thesis's speeds of the nearest printed cadence (Table
4-4, its amputee: 84.3, 106.8, 126.5 steps/min at 1, 1.5, 2 m/s), whose Table 7-1 knee RMSEs
are 2.85, 8.75 and 37 deg; the references are Winter's, not the thesis's subject's.

Usage: python3 examples/python/biped_experiment.py [--quick] [--pool N] [out_prefix]
  (needs python3-numpy and python3-cmaes; writes <out_prefix>_gains.txt, the tuned gains, and
  <out_prefix>.csv, the knee over the swing; --quick: a few generations, for make test)
Ends with summary lines `name = value unit`.
"""
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "python"))
import walkmech  # noqa: E402
from walkmech import optimize  # noqa: E402

CADENCES = {"slow": 87.0, "natural": 105.0, "fast": 123.0}  # steps/min (our assumption)
# the thesis's speed of the nearest cadence (Table 4-4, amputee) and its Table 7-1 knee RMSE (deg)
PAIRED = {"slow": ("1 m/s", 84.27, 2.85), "natural": ("1.5 m/s", 106.82, 8.75),
          "fast": ("2 m/s", 126.45, 37.0)}
SPRING_RANGE = [math.log10(8000.0), math.log10(14000.0)]  # Table 5-1's springs, log10 N/m
SPRING_FREE = [1.0, 5.0]
INERTIA = [1.5, 0.3, 0.006, 1.5, 0.3, 0.006, 12.0]  # per generator, kg m^2 (for kd: our estimate)
H = 2.5e-5  # RK4 step: the damped ground (wm_biped_toronto) is converged from 3e-5 down


def winter(name):
    path = os.path.join(ROOT, "data", "winter1991_%s_2pct.csv" % name)
    lines = [l for l in open(path) if not l.startswith("#")]
    head = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in l.split(",")] for l in lines[1:] if l.strip()])
    col = {n: rows[:, i] for i, n in enumerate(head)}
    return (np.radians(col["hip_angle_deg_avg"]), np.radians(col["knee_angle_deg_avg"]),
            np.radians(col["ankle_angle_deg_avg"]), col["grf_vertical_N_per_kg_avg"])


def hip_path(wm, case):
    """The hips' path of the hip-position-controlled run (Toronto MHSc sec 7.1 drives the hips
    with Fourier fits of its subject's measured hip marker; here the measured hip motion of
    Winter 2009 App. A, one stride from right heel contact, frames 28-96): z the greater
    trochanter's height, x the HAT's forward velocity integrated (its mean as vx, the rest as a
    displacement); the stride's time scaled to the cadence's period, the stride length kept
    (our assumption), shifted to the problem's time (0 at the right toe-off) and started where
    the pose puts the hips."""
    path = os.path.join(ROOT, "data", "winter2009_appA_frames.csv")
    lines = [l for l in open(path) if not l.startswith("#")]
    head = lines[0].strip().split(",")
    rows = [l.strip().split(",") for l in lines[1:] if l.strip()]
    stride = [r for r in rows if 28 <= int(r[0]) <= 96]  # 69 frames, 0.987 s at 69.9 Hz
    gtr = np.array([float(r[head.index("hip_marker_y")]) for r in stride])
    vx = np.array([float(r[head.index("hat_vx")]) for r in stride])
    n, t_w, period = len(stride), 69 / 69.9, case["period"]
    v_mean = float(np.mean(vx))
    disp = np.concatenate([[0.0], np.cumsum(0.5 * (vx[1:] + vx[:-1]) - v_mean) * (t_w / n)])
    fits = {}
    for key, samples in (("x", disp - np.mean(disp)), ("z", gtr)):
        y = np.ascontiguousarray(samples, dtype=np.float64)
        f = wm.wm_fourier_t()
        wm.check(wm.wm_fourier_fit(wm.pointer(y), n, period, 8, f))
        fits[key] = wm.wm_fourier_shift(f, case["t0"])
    fx, fz = fits["x"], fits["z"]
    fz.a0 += case["y0"][1] - wm.wm_fourier_eval(fz, 0.0, None, None)
    x0 = case["y0"][0] - wm.wm_fourier_eval(fx, 0.0, None, None)
    return {"x0": x0, "vx": v_mean * t_w / period,
            "x": (fx.a0, fx.w, list(fx.a)[:fx.n], list(fx.b)[:fx.n]),
            "z": (fz.a0, fz.w, list(fz.a)[:fz.n], list(fz.b)[:fz.n])}


def fourier(wm, samples, period):
    y = np.ascontiguousarray(samples[:50], dtype=np.float64)
    f = wm.wm_fourier_t()
    wm.check(wm.wm_fourier_fit(wm.pointer(y), 50, period, 8, f))
    return (f.a0, f.w, list(f.a)[:f.n], list(f.b)[:f.n]), f


def setup(wm, name):
    """The references (in the problem's time: 0 at the right toe-off), the swing's duration,
    eq 5's ranges and the initial state of one cadence."""
    hip, knee, ankle, fz = winter(name)
    period = 120.0 / CADENCES[name]
    idx = (walkmech.ctypes.c_int * 4)()
    if wm.wm_gait_toe_offs(wm.reals(list(fz)), 51, 0.5, idx, 4) < 1:
        raise RuntimeError("no toe-off")
    t0 = period * idx[0] / 50.0
    duration = period - t0
    refs, fits = {}, {}
    coord, rate = wm.reals(7), wm.reals(7)
    for leg, shift in ((0, 0), (1, 25)):  # the left leg half a stride (25 samples) later
        for j, series in enumerate((hip, knee, ankle)):
            g = 3 * leg + j
            _, f = fourier(wm, np.roll(series[:50], shift), period)
            f = wm.wm_fourier_shift(f, t0)  # time 0 at the toe-off
            fits[g] = f
            refs[g] = (f.a0, f.w, list(f.a)[:f.n], list(f.b)[:f.n])
            d = walkmech.ctypes.c_double()
            coord[g] = wm.wm_fourier_eval(f, 0.0, walkmech.ctypes.byref(d), None)
            rate[g] = d.value
    refs[6] = (0.0, 2 * math.pi / period, [], [])  # the HAT upright
    y = wm.reals(wm.WM_BIPED_STATES)
    wm.check(wm.wm_biped_pose(wm.wm_biped_toronto(), coord, rate, 1, 0.0, 1e-3, y))
    ranges = [max(np.ptp([wm.wm_fourier_eval(fits[g], duration * i / 40.0, None, None)
                          for i in range(41)]), 1e-3) for g in range(6)] + [0.2]
    return {"refs": refs, "y0": list(y), "duration": duration, "h": H, "n_samples": 40,
            "ranges": ranges, "t0": t0, "period": period}


class GainCost(optimize.BipedTrackingCost):
    """x: log10 kp of the free generators, kd = 2 sqrt(kp I) (critical damping)."""

    def gains(self, x):
        out = []
        for g, v in zip(self.spec["free"], x):
            kp = 10.0 ** float(v)
            out += [kp, 2.0 * math.sqrt(kp * INERTIA[g])]
        return out


class KneeCost(optimize.BipedTrackingCost):
    """x: (log10 of the All-Terrain knee's friction scale, log10 of its assist rate in N/m:
    wm_atk_tuned); the generators' gains fixed; the cost is the knee's alone (ranges 0
    elsewhere). With several specs, the mean over them: one setting for all cadences."""

    def __init__(self, specs):
        optimize.BipedTrackingCost.__init__(self, specs[0])
        self.parts = [optimize.BipedTrackingCost(sp) for sp in specs]
        self.defaults = None

    def __getstate__(self):
        return {"spec": self.spec, "_built": None, "_knee": None, "parts": self.parts,
                "defaults": None}

    def __call__(self, x, record=None):
        wm = self.parts[0].library()
        if self.defaults is None:  # each part's knee as built, before any setting
            self.defaults = [type(p.knee().atk).from_buffer_copy(p.knee().atk) for p in self.parts]
        total = 0.0
        for part, base in zip(self.parts, self.defaults):
            part.knee().atk = wm.wm_atk_tuned(base, 10.0 ** float(x[0]), 10.0 ** float(x[1]))
            total += part(np.zeros(0), record)
        return total / len(self.parts)


def knee_rmse(case, record):
    """The right knee's RMSE (deg) over the swing against its reference, from a record."""
    a0, w, a, b = case["refs"][1]
    err = []
    for i, row in enumerate(record):
        t = case["duration"] * (i + 1) / case["n_samples"]
        ref = a0 + sum(a[k] * math.cos((k + 1) * w * t) + b[k] * math.sin((k + 1) * w * t)
                       for k in range(len(a)))
        err.append(row[1] - ref)
    return math.degrees(math.sqrt(np.mean(np.square(err))))


def joints_rmse(case, record):
    """The RMSE (deg) of each of the six joints against its reference."""
    out = []
    for g in range(6):
        a0, w, a, b = case["refs"][g]
        e = []
        for i, row in enumerate(record):
            t = case["duration"] * (i + 1) / case["n_samples"]
            e.append(row[g] - (a0 + sum(a[k] * math.cos((k + 1) * w * t) +
                                        b[k] * math.sin((k + 1) * w * t) for k in range(len(a)))))
        out.append(math.degrees(math.sqrt(np.mean(np.square(e)))))
    return out


def spec_for(case, free, gains, ranges=None, knee=None, hip=None):
    return {"gains": gains, "free": free, "refs": case["refs"], "y0": case["y0"],
            "duration": case["duration"], "h": case["h"], "n_samples": case["n_samples"],
            "ranges": ranges or case["ranges"], "target": None, "knee": knee, "model": "toronto",
            "hip_path": hip}


def main():
    import argparse
    ap = argparse.ArgumentParser(description="CMA-ES for the biped's generator gains and the "
                                 "All-Terrain knee's settings at Winter's three cadences")
    ap.add_argument("out_prefix", nargs="?", default=None,
                    help="writes <out_prefix>_gains.txt, .csv and _convergence.csv (nothing by default)")
    ap.add_argument("--quick", action="store_true", help="a few generations, for make test")
    ap.add_argument("--pool", type=int, default=2, help="worker processes (2)")
    a = ap.parse_args()
    if a.pool < 1:
        ap.error("--pool takes a count of at least 1")
    quick, procs, prefix = a.quick, a.pool, a.out_prefix
    wm = walkmech.load()
    start = time.perf_counter()
    gens, knee_gens = (3, 2) if quick else (40, 15)
    print("the biped on Winter's references, CMA-ES with %d generations a cadence" % gens)
    cases, gains, hip_gains, out, history = {}, {}, {}, {}, {}
    for name in CADENCES:
        case = setup(wm, name)
        cases[name] = case
        print("%s: toe-off at %.3f s of a %.3f s stride, the swing %.3f s" %
              (name, case["t0"], case["period"], case["duration"]))
        cost = GainCost(spec_for(case, list(range(7)), {g: (0.0, 0.0) for g in range(7)}))
        pool = optimize.PoolEvaluator(cost, procs)
        res = optimize.minimize(pool, [3.5] * 7, 0.5, seed=1, generations=gens,
                                bounds=[[1.0, 5.5]] * 7, log=lambda s: print("  " + s))
        pool.close()
        history[name] = res.history
        record = []
        cost(res.x, record)
        g = cost.gains(res.x)
        gains[name] = {k: (g[2 * k], g[2 * k + 1]) for k in range(7)}
        out[name] = {"joints": joints_rmse(case, record)}
        # the All-Terrain knee in place of the right knee's generator
        fixed = dict(gains[name])
        fixed[1] = (0.0, 0.0)
        knee_spec = spec_for(case, [], fixed, knee={"kind": wm.WM_KNEE_ATK, "atk_spring": 1})
        c = optimize.BipedTrackingCost(knee_spec)
        record = []
        c(np.zeros(0), record)
        out[name]["knee"] = knee_rmse(case, record)
        out[name]["record_atk"] = record
        # the hip-position-controlled model (sec 7.1): the hips driven, the gains found again,
        # then the All-Terrain knee at 11 kN/m (Table 7-2)
        hip = hip_path(wm, case)
        cost = GainCost(spec_for(case, list(range(7)), {g: (0.0, 0.0) for g in range(7)}, hip=hip))
        pool = optimize.PoolEvaluator(cost, procs)
        res = optimize.minimize(pool, [3.5] * 7, 0.5, seed=5, generations=gens,
                                bounds=[[1.0, 5.5]] * 7, log=lambda s: print("  hips driven " + s))
        pool.close()
        g = cost.gains(res.x)
        hip_gains[name] = {k: (g[2 * k], g[2 * k + 1]) for k in range(7)}
        fixed = dict(hip_gains[name])
        fixed[1] = (0.0, 0.0)
        c = optimize.BipedTrackingCost(spec_for(case, [], fixed, hip=hip,
                                                knee={"kind": wm.WM_KNEE_ATK, "atk_spring": 1}))
        record = []
        c(np.zeros(0), record)
        out[name]["hip_knee"] = knee_rmse(case, record)
    # tune the All-Terrain knee: per cadence inside the thesis's springs and free, then one
    # setting for the three inside the thesis's springs
    only_knee = [0.0, 1.0] + [0.0] * 5
    x0 = [0.0, math.log10(11000.0)]
    specs = {}
    for name, case in cases.items():
        fixed = dict(gains[name])
        fixed[1] = (0.0, 0.0)
        specs[name] = spec_for(case, [], fixed, ranges=[r * m for r, m in zip(case["ranges"], only_knee)],
                               knee={"kind": wm.WM_KNEE_ATK, "atk_spring": 1})
        kc = KneeCost([specs[name]])
        for key, springs, seed in (("tuned", SPRING_RANGE, 2), ("free", SPRING_FREE, 4)):
            pool = optimize.PoolEvaluator(kc, procs)
            res = optimize.minimize(pool, x0, 0.3, seed=seed, generations=knee_gens,
                                    bounds=[[-1.5, 1.5], springs],
                                    log=lambda s: print("  %s knee (%s) %s" % (name, key, s)))
            pool.close()
            record = []
            kc(res.x, record)
            out[name][key] = knee_rmse(case, record)
            out[name][key + "_x"] = res.x
    kc = KneeCost([specs[n] for n in cases])
    pool = optimize.PoolEvaluator(kc, procs)
    res = optimize.minimize(pool, x0, 0.3, seed=3, generations=knee_gens,
                            bounds=[[-1.5, 1.5], SPRING_RANGE],
                            log=lambda s: print("  all cadences knee " + s))
    pool.close()
    for name, case in cases.items():
        one = KneeCost([specs[name]])
        record = []
        one(res.x, record)
        out[name]["one"] = knee_rmse(case, record)
    wall = time.perf_counter() - start
    if prefix:
        names, values = [], []
        for name in CADENCES:
            for g in range(7):
                names += ["%s_kp_%d" % (name, g), "%s_kd_%d" % (name, g)]
                values += list(gains[name][g])
            for g in range(7):
                names += ["%s_hip_kp_%d" % (name, g), "%s_hip_kd_%d" % (name, g)]
                values += list(hip_gains[name][g])
            names += ["%s_atk_friction_scale" % name, "%s_atk_assist_N_per_m" % name,
                      "%s_atk_free_friction_scale" % name, "%s_atk_free_assist_N_per_m" % name]
            values += [10 ** out[name]["tuned_x"][0], 10 ** out[name]["tuned_x"][1],
                       10 ** out[name]["free_x"][0], 10 ** out[name]["free_x"][1]]
        names += ["all_atk_friction_scale", "all_atk_assist_N_per_m"]
        values += [10 ** res.x[0], 10 ** res.x[1]]
        optimize.write_parameters(
            prefix + "_gains.txt", names, values,
            comment="written by examples/python/biped_experiment.py (CMA-ES, python3-cmaes, seeds 1-3,"
                    " %d and %d generations) on %s; read by examples/biped_swing.c"
                    % (gens, knee_gens, time.strftime("%Y-%m-%d")))
        with open(prefix + "_convergence.csv", "w") as f:
            f.write("cadence,generation,best,median,sigma\n")
            for name, hist in history.items():
                for gen, best, median, sigma, _ in hist:
                    f.write("%s,%d,%.6g,%.6g,%.6g\n" % (name, gen, best, median, sigma))
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots(1, 2, figsize=(11, 4))
            for i, (name, hist) in enumerate(history.items()):
                gen, colour = [h[0] for h in hist], "C%d" % i  # one colour a cadence
                ax[0].semilogy(gen, [h[1] for h in hist], color=colour, label=name + " best")
                ax[0].semilogy(gen, [h[2] for h in hist], color=colour, ls=":",
                               label=name + " median")
                ax[1].semilogy(gen, [h[3] for h in hist], color=colour, label=name)
            ax[0].set_xlabel("generation")
            ax[0].set_ylabel("eq 5 cost (mean over the swing)")
            ax[0].set_title("CMA-ES on the generators' gains")
            ax[0].legend(fontsize=8)
            ax[1].set_xlabel("generation")
            ax[1].set_ylabel("step size sigma (log10 gain units)")
            ax[1].set_title("its step size")
            ax[1].legend(fontsize=8)
            fig.tight_layout()
            fig.savefig(prefix + "_convergence.png", dpi=100)
            print("wrote %s_convergence.png" % prefix)
        except ImportError:
            print("no python3-matplotlib: %s_convergence.csv only" % prefix)
        with open(prefix + ".csv", "w") as f:
            f.write("cadence,t_s,knee_atk_deg\n")
            for name, case in cases.items():
                for i, row in enumerate(out[name]["record_atk"]):
                    f.write("%s,%.4f,%.3f\n" % (name, case["duration"] * (i + 1) / case["n_samples"],
                                                math.degrees(row[1])))
    print("\n%8s %16s %12s %14s %12s %14s %18s" % ("cadence", "joints RMSE max", "knee (ATK)",
                                                    "tuned 8-14kN", "tuned free", "one setting",
                                                    "thesis (Table 7-1)"))
    for name in CADENCES:
        o = out[name]
        print("%8s %16.3f %12.2f %14.2f %12.2f %14.2f %10s %6.2f" %
              (name, max(o["joints"]), o["knee"], o["tuned"], o["free"], o["one"], PAIRED[name][0],
               PAIRED[name][2]))
    for name in CADENCES:
        print("joints_rmse_max_deg_%s = %.3f deg" % (name, max(out[name]["joints"])))
    for name in CADENCES:
        print("knee_rmse_deg_%s = %.2f deg" % (name, out[name]["knee"]))
    for name in CADENCES:
        print("knee_rmse_tuned_deg_%s = %.2f deg (spring 8-14 kN/m: %.0f N/m)" %
              (name, out[name]["tuned"], 10 ** out[name]["tuned_x"][1]))
    for name in CADENCES:
        print("knee_rmse_tuned_free_deg_%s = %.2f deg (spring %.0f N/m)" %
              (name, out[name]["free"], 10 ** out[name]["free_x"][1]))
    for name in CADENCES:
        print("knee_rmse_one_setting_deg_%s = %.2f deg" % (name, out[name]["one"]))
    for name in CADENCES:
        print("knee_rmse_hips_driven_deg_%s = %.2f deg" % (name, out[name]["hip_knee"]))
    print("one_setting_atk_friction_scale = %.3f" % (10 ** res.x[0]))
    print("one_setting_atk_assist_N_per_m = %.0f N/m" % (10 ** res.x[1]))
    print("optimisation_wall_s = %.1f s" % wall)


if __name__ == "__main__":
    main()
