"""reflex_optimize.py - CMA-ES for the reflex walker's parameters (Timmers eq 3).

Geyer & Herr 2010's published reflex gains and initial pose make our walker (bodies.h's
wm_walker_*: the library's biped, contact, Hill muscles and reflex laws) shuffle and fall:
our equations are not his Simulink model (the contact's stick law, the stops, the HAT's
inertia about its centre of mass, a fixed 0.1 ms RK4 step), and Timmers, Song & Geyer, Thatte
and SCONE all re-optimise the published set for their own models. This script does the same
with the library's tooling: CMA-ES (python3-cmaes through walkmech.optimize), a process per
core, each candidate one run of the library's walker through the shared object
(walkmech.optimize.WalkerCost: wm_walker_run and wm_walker_cost, Timmers eq 3 with Table I's
factors: cost of transport, |v - 1.2 m/s|, stop torques, the share of S not walked).

The parameters are the reflex gains and offsets (not the delays) and the initial pose, 31 in
all, searched as x = (p - p_published) / scale with scale = |p_published| (at least a floor
per kind), so sigma0 is a relative step. Stages of growing run length (a curriculum: 5, 10,
20 s) start each from the last stage's best.

Usage: python3 examples/python/reflex_optimize.py [--pool N] [--seed K] [--quick] [--free]
           [--by-distance] [--amputee | --cmg | --walkmech] [--terrains N] [--start FILE]
           [--sigma S] [--stages 5:80,10:40,20:30] [--option NAME=VALUE ...] [--out FILE]
           [--quality W] [--device W] [--speed W] [--float]
  (the cost: Timmers eq 3 plus each weighted term: walkmech.optimize.gait_penalty,
  device_penalty (with --walkmech), speed_penalty; --float: the mean of the double and float runs)
  (needs build/libwalkmech.so: `make shared`; writes the best parameters with a header saying
  how they were found to FILE, by default build/<walker|amputee|amputee_cmg|amputee_walkmech>_params.txt (the
  shipped files under data/ are replaced only when --out names one), and
  <out>_convergence.csv; --quick: two short generations, for make test)
Ends with summary lines `name = value unit`.
"""
import argparse
import datetime
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
from walkmech import optimize  # noqa: E402

ANGLES = {"phi_off", "theta_ref", "stance_hip", "stance_knee", "stance_ankle", "swing_hip",
          "swing_knee", "swing_ankle", "trunk", "p_phi_off", "p_theta_ref"}


def published(amputee, cmg, options=None, walkmech=False):
    c = optimize.WalkerCost(options, amputee=amputee, cmg=cmg, walkmech=walkmech)
    return c.names(), np.array(c.start())


# The search's box, in physical units: gains non-negative, offsets of normalised lengths near
# 1, angles within a walking pose (our bounds: they keep each reflex law the law it is, e.g. a
# positive force feedback stays positive); the prosthetic leg's p_* as their intact namesakes.
BOX = {"s0": (0.001, 0.1), "g_sol": (0.3, 3), "g_solta": (0, 2), "g_ta": (0, 3),
       "loff_ta": (0.5, 1.0), "g_gas": (0.2, 3), "g_vas": (0.3, 3), "s0_vas": (0, 0.3),
       "k_phi": (0, 5), "phi_off": (0, 0.5), "kp": (0.5, 5), "kd": (0, 1), "s0_bal": (0, 0.3),
       "theta_ref": (0, 0.3), "k_glu": (0, 1.5), "delta_s": (0, 0.6), "g_hfl": (0, 3),
       "loff_hfl": (0.4, 1.0), "g_hamhfl": (0, 10), "loff_ham": (0.6, 1.2), "k_lean": (0, 4),
       "g_ham": (0, 2), "g_glu": (0, 2), "speed": (0.8, 1.8), "stance_hip": (-0.2, 0.4),
       "stance_knee": (0.05, 0.4), "stance_ankle": (-0.2, 0.3), "swing_hip": (0.2, 0.9),
       "swing_knee": (0.05, 0.8), "swing_ankle": (-0.3, 0.3), "trunk": (-0.1, 0.3)}


def box(names, p0, scale):
    lo = np.array([BOX[n[2:] if n.startswith("p_") else n][0] for n in names], dtype=float)
    hi = np.array([BOX[n[2:] if n.startswith("p_") else n][1] for n in names], dtype=float)
    return np.stack([(lo - p0) / scale, (hi - p0) / scale], axis=1)


def scales(names, p0):
    floor = [0.1 if n in ANGLES else 0.05 if n.startswith("s0") else 0.1 for n in names]
    return np.maximum(np.abs(p0), floor)


class ScaledCost(object):
    """Cost of x (scaled: p = p0 + x scale) of the library's walker, in this process."""

    def __init__(self, p0, scale, duration, a, terrains=1):
        self.p0, self.scale = p0, scale
        make = lambda real: optimize.WalkerCost(a.options, amputee=a.amputee, cmg=a.cmg, duration=duration,
                                                by_distance=a.by_distance, terrains=terrains,
                                                quality=a.quality, walkmech=a.walkmech,
                                                device=a.device, speed=a.speed, real=real)
        self.walker = make("double")
        # --float: the mean with the float library's run of the same set (a gait that walks in
        # both precisions is not on the edge of its basin)
        self.walker_float = make("float") if getattr(a, "float", False) else None

    def params(self, x):
        return self.p0 + np.asarray(x) * self.scale

    def __call__(self, x):
        p = self.params(x)
        if self.walker_float is None:
            return self.walker(p)
        return 0.5 * (self.walker(p) + self.walker_float(p))


def checkpoint(out, names, p0, scale, x, f, duration, cost):
    """The stage's best so far, to <out>.best (a search cut short keeps its progress)."""
    opts = cost.walker.options()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    optimize.write_parameters(out + ".best", list(names) + [n for n, _ in opts],
                              list(p0 + x * scale) + [v for _, v in opts],
                              comment="the search's best so far (cost %.6g on %g s runs); "
                              "the search writes %s when it ends" % (f, duration, os.path.basename(out)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pool", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sigma", type=float, default=0.15)
    ap.add_argument("--stages", default="5:80,10:40,20:30")
    ap.add_argument("--start", default=None, help="a parameter file to start from")
    ap.add_argument("--out", default=None,
                    help="the parameter file to write (default build/<walker>_params.txt)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--amputee", action="store_true", help="the transfemoral amputee with the 3R60")
    ap.add_argument("--cmg", action="store_true",
                    help="the amputee with Timmers's CMG in the prosthetic shank (walk control)")
    ap.add_argument("--walkmech", action="store_true",
                    help="the amputee with the WalkMECH device in place of the 3R60 (wm_walker_use_walkmech)")
    ap.add_argument("--free", action="store_true", help="no box on the parameters")
    ap.add_argument("--float", action="store_true",
                    help="the search's cost the mean of the run in double and in float "
                         "(needs build/libwalkmech_float.so: make shared)")
    ap.add_argument("--terrains", type=int, default=1,
                    help="the mean cost over Timmers's first N terrains (flat, then rough)")
    ap.add_argument("--by-distance", action="store_true",
                    help="the search's cost measures the run not walked by distance")
    ap.add_argument("--device", type=float, default=0.0,
                    help="with --walkmech: weight of the device's term (walkmech.optimize.device_penalty: "
                         "the stance knee over 2 deg, the foot's contacts in swing) in the search's cost")
    ap.add_argument("--speed", type=float, default=0.0,
                    help="weight of the term for the speed short of the walker's v_ref "
                         "(walkmech.optimize.speed_penalty) in the search's cost")
    ap.add_argument("--quality", type=float, default=0.0,
                    help="weight of the gait-quality term (walkmech.optimize.gait_penalty) in the "
                         "search's cost (0: Timmers eq 3 alone)")
    ap.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                    help="a model option for every run (wm_walker_option_name: e.g. ros2=1, "
                         "h=0.0002 for the implicit stepper); repeatable, written to the output")
    a = ap.parse_args()
    a.options = []
    for o in a.option:
        name, eq, value = o.partition("=")
        try:
            a.options.append((name, float(value)))
        except ValueError:
            ap.error("--option takes NAME=VALUE, not %r" % o)
        if not eq:
            ap.error("--option takes NAME=VALUE, not %r" % o)
    if not 1 <= a.terrains <= 4:
        ap.error("--terrains takes 1..4")
    if a.walkmech and a.cmg:
        ap.error("--walkmech and --cmg exclude each other (the CMG rides on the 3R60 amputee)")
    if a.device and not a.walkmech:
        ap.error("--device weighs the WalkMECH device's goal: it needs --walkmech")
    a.amputee = a.amputee or a.cmg or a.walkmech
    kind = "amputee_cmg" if a.cmg else "amputee_walkmech" if a.walkmech else "amputee" if a.amputee else "walker"
    if a.quick:
        a.stages, a.out = "2:2", os.path.join(ROOT, "build", kind + "_params_quick.txt")
    if a.out is None:
        a.out = os.path.join(ROOT, "build", kind + "_params.txt")
    body = ["--cmg"] if a.cmg else ["--walkmech"] if a.walkmech else ["--amputee"] if a.amputee else []
    flags = body + (["--terrains", str(a.terrains)] if a.terrains > 1 else []) + \
        ["--option %s=%g" % o for o in a.options]
    names, p0 = published(a.amputee, a.cmg, a.options, a.walkmech)
    scale = scales(names, p0)
    x = np.zeros(len(names))
    if a.start:
        # a start file's values; the prosthetic leg's p_* gains from the intact leg's if absent
        start = dict(optimize.read_parameters(a.start))
        x = (np.array([start.get(n, start.get(n[2:], v) if n.startswith("p_") else v)
                       for n, v in zip(names, p0)]) - p0) / scale
    t0 = time.perf_counter()
    history, evaluations = [], 0
    for stage in a.stages.split(","):
        duration, generations = float(stage.split(":")[0]), int(stage.split(":")[1])
        cost = ScaledCost(p0, scale, duration, a, a.terrains)
        ev = optimize.PoolEvaluator(cost, a.pool) if a.pool > 1 else optimize.SerialEvaluator(cost)
        print("stage: %.0f s runs, %d generations, from cost %.6g" % (duration, generations, cost(x)))
        sys.stdout.flush()
        r = optimize.minimize(ev, x, a.sigma, seed=a.seed, generations=generations,
                              bounds=None if a.free else box(names, p0, scale),
                              log=lambda s: (print(s), sys.stdout.flush()),
                              on_best=lambda xb, fb, d=duration: checkpoint(a.out, names, p0, scale,
                                                                              xb, fb, d, cost))
        if hasattr(ev, "close"):
            ev.close()
        if r.x is not None and r.cost <= cost(x):
            x = r.x
        evaluations += r.evaluations
        history += [(duration,) + h for h in r.history]
    wall = time.perf_counter() - t0
    # the record: a 20 s run on flat ground (what reflex_walker runs), eq 3 as printed
    flat = argparse.Namespace(**dict(vars(a), by_distance=False, quality=0.0, device=0.0, speed=0.0, float=False))
    last = ScaledCost(p0, scale, 20.0, flat)
    final = last.walker.answer(last.params(x))
    p = p0 + x * scale
    moved = np.abs(p - p0) / scale
    header = ("written by examples/python/reflex_optimize.py %s%s(CMA-ES, python3-cmaes, seed %d, "
              "stages %s, sigma %.3g) on %s from %s;\n"
              "read by examples/reflex_walker.c. %d evaluations in %.0f s; a 20 s run: cost "
              "%.6g, walked %.2f s" % (" ".join(flags + (["--by-distance"] if a.by_distance else []) +
                                                 (["--quality", "%g" % a.quality] if a.quality > 0 else []) +
                                                 (["--device", "%g" % a.device] if a.device > 0 else []) +
                                                 (["--speed", "%g" % a.speed] if a.speed > 0 else []) +
                                                 (["--float"] if a.float else [])) + " ",
                                       "--free " if a.free else "",
                                       a.seed, a.stages, a.sigma, datetime.date.today(),
                                       os.path.relpath(a.start, ROOT) if a.start else "Geyer's published set",
                                       evaluations, wall, final[0], final[1]))
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    # the model options the set was found with (Geyer's configuration: wm_walker_default's)
    opts = last.walker.options()
    optimize.write_parameters(a.out, names + [n for n, _ in opts], list(p) + [v for _, v in opts],
                              comment=header)
    conv = os.path.splitext(a.out)[0] + "_convergence.csv"
    with open(conv, "w") as f:
        f.write("run_s,generation,best,median,sigma,evaluations_per_s\n")
        for h in history:
            f.write("%g,%d,%.9g,%.9g,%.6g,%.3f\n" % h)
    print("\nparameter          published        found   moved (in scales)")
    for n, v0, v, m in zip(names, p0, p, moved):
        print("%-14s %12.5g %12.5g   %.3f" % (n, v0, v, m))
    print("\nparameters_file = %s" % os.path.relpath(a.out, ROOT))
    print("evaluations = %d" % evaluations)
    print("wall_s = %.1f s" % wall)
    print("cost_20s = %.6g" % final[0])
    print("walked_20s_run_s = %.3f s" % final[1])
    print("largest_move = %.4f scales" % float(np.max(moved)))
    print("median_move = %.4f scales" % float(np.median(moved)))


if __name__ == "__main__":
    main()
