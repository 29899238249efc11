"""reflex_optimize.py - CMA-ES for the reflex walker's parameters (Timmers eq 3).

Geyer & Herr 2010's published reflex gains and initial pose make our walker (examples/walker.h:
the library's biped, contact, Hill muscles and reflex laws) shuffle a step or two and stop:
our equations are not his Simulink model (the contact's stick law, the stops, the HAT's
inertia about its centre of mass, a fixed 0.1 ms RK4 step), and Timmers, Song & Geyer, Thatte
and SCONE all re-optimise the published set for their own models. This script does the same
with the library's tooling: CMA-ES (python3-cmaes through walkmech.optimize), a process per
core, each candidate one run of `build/examples/reflex_walker --cost S` (Timmers eq 3 with
Table I's factors: cost of transport, |v - 1.2 m/s|, stop torques, the share of S not walked).

The parameters are the reflex gains and offsets (not the delays) and the initial pose, 31 in
all, searched as x = (p - p_published) / scale with scale = |p_published| (at least a floor
per kind), so sigma0 is a relative step. Stages of growing run length (a curriculum: 5, 10,
20 s) start each from the last stage's best.

Usage: python3 examples/python/reflex_optimize.py [--pool N] [--seed K] [--quick]
           [--stages 5:60,10:30,20:20] [--out data/walker_params.txt]
  (needs build/examples/reflex_walker: `make examples`; writes the best parameters with a
  header saying how they were found, and <out>_convergence.csv; --quick: two short
  generations, for make test, written to build/)
Ends with summary lines `name = value unit`.
"""
import argparse
import datetime
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
from walkmech import optimize  # noqa: E402

WALKER = os.path.join(ROOT, "build", "examples", "reflex_walker")
ANGLES = {"phi_off", "theta_ref", "stance_hip", "stance_knee", "stance_ankle", "swing_hip",
          "swing_knee", "swing_ankle", "trunk"}


def published():
    out = subprocess.run([WALKER, "--published", "--list"], check=True, stdout=subprocess.PIPE,
                         universal_newlines=True).stdout
    rows = [line.split() for line in out.splitlines() if line.strip()]
    return [r[0] for r in rows], np.array([float(r[1]) for r in rows])


def scales(names, p0):
    floor = [0.1 if n in ANGLES else 0.05 if n.startswith("s0") else 0.1 for n in names]
    return np.maximum(np.abs(p0), floor)


class WalkerCost(object):
    """Cost of x (scaled) through one reflex_walker --cost server per process."""

    def __init__(self, p0, scale, duration, by_distance=False):
        self.p0, self.scale = p0, scale
        self.program = optimize.ProgramCost([WALKER, "--published", "--cost", str(duration)] +
                                            (["--by-distance"] if by_distance else []))

    def params(self, x):
        return self.p0 + np.asarray(x) * self.scale

    def __call__(self, x):
        return self.program(self.params(x))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pool", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sigma", type=float, default=0.15)
    ap.add_argument("--stages", default="5:60,10:30,20:20")
    ap.add_argument("--start", default=None, help="a parameter file to start from")
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "walker_params.txt"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--by-distance", action="store_true",
                    help="the search's cost measures the run not walked by distance")
    a = ap.parse_args()
    if a.quick:
        a.stages, a.out = "2:2", os.path.join(ROOT, "build", "walker_params_quick.txt")
    names, p0 = published()
    scale = scales(names, p0)
    x = np.zeros(len(names))
    if a.start:
        start = dict(optimize.read_parameters(a.start))
        x = (np.array([start.get(n, v) for n, v in zip(names, p0)]) - p0) / scale
    t0 = time.perf_counter()
    history, evaluations = [], 0
    for stage in a.stages.split(","):
        duration, generations = float(stage.split(":")[0]), int(stage.split(":")[1])
        cost = WalkerCost(p0, scale, duration, a.by_distance)
        ev = optimize.PoolEvaluator(cost, a.pool) if a.pool > 1 else optimize.SerialEvaluator(cost)
        print("stage: %.0f s runs, %d generations, from cost %.6g" % (duration, generations, cost(x)))
        sys.stdout.flush()
        r = optimize.minimize(ev, x, a.sigma, seed=a.seed, generations=generations,
                              log=lambda s: (print(s), sys.stdout.flush()))
        if hasattr(ev, "close"):
            ev.close()
        if r.x is not None and r.cost <= cost(x):
            x = r.x
        evaluations += r.evaluations
        history += [(duration,) + h for h in r.history]
    wall = time.perf_counter() - t0
    final = WalkerCost(p0, scale, 20.0).program.answer(WalkerCost(p0, scale, 20.0).params(x))
    p = p0 + x * scale
    moved = np.abs(p - p0) / scale
    header = ("written by examples/python/reflex_optimize.py (CMA-ES, python3-cmaes, seed %d, "
              "stages %s, sigma %.3g) on %s from Geyer's published set;\n"
              "read by examples/reflex_walker.c. %d evaluations in %.0f s; a 20 s run: cost "
              "%.6g, walked %.2f s" % (a.seed, a.stages, a.sigma, datetime.date.today(),
                                       evaluations, wall, final[0], final[1]))
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    optimize.write_parameters(a.out, names, p, comment=header)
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
