"""walkmech_search.py - CMA-ES for the WalkMECH device's own parameters, on ten strides.

Unal et al. 2010 print the WalkMECH laws but not one of their constants, and none of its
geometry: every number of the library's WalkMECH leg is our assumption. This script chooses
them so that the device does what the paper says it does, on Winter's hip motion: the knee held
straight in stance by hyperextension, clean swings (no toe contact between toe-off and heel
strike), and strides that repeat. Each candidate is one run of the example
`build/examples/walkmech_stride --cost --params FILE --strides N`: its `search_cost` is 100 for
each stride not completed, and for each completed one the squared excess of the stance knee
over 2 deg (ten times), of the heel strike's lateness (in 30 ms), of the swing knee's distance
from Winter's peak (in 10 deg) and 50 for each toe contact in swing (walk_cost in the example).

The searched parameters (BOX below, in their units) are the alignment, the stops, C2's geometry
and its two softest stages, C3, CL, the slider's release angle and rail friction, the hip's PD
and the sound leg's regulator; the rest keep the example's values. The search moves in the box
scaled to [0, 1] (logarithmically for the stiffnesses and gains). CMA-ES is python3-cmaes.

Usage: python3 examples/python/walkmech_search.py [--start FILE] [--seed K] [--sigma S]
           [--generations G] [--pop N] [--pool P] [--strides N] [--out FILE] [--quick]
  (needs build/examples/walkmech_stride: `make examples`; writes the best parameters, a header
  saying how they were found, to FILE, by default build/walkmech_params.txt: data/ is never
  written unless --out names it; --quick: two generations of four, for make test)
Ends with summary lines `name = value unit`.
"""
import argparse
import datetime
import math
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
EXAMPLE = os.path.join(ROOT, "build", "examples", "walkmech_stride")

# name: (low, high, log scale) -- our box: a plausible adult prosthesis, every stiffness and
# damping positive, the stops where a walking ankle and knee reach
BOX = {
    "knee_alignment": (0.0, 0.06, False),   # m, the ankle ahead of the knee's axis
    "knee_stop_lo": (math.radians(-5), 0.0, False),  # the hyperextension stop
    "knee_stop_k": (500.0, 8000.0, True),   # N m/rad
    "knee_stop_c": (5.0, 100.0, True),      # N m s/rad
    "ankle_stop_lo": (math.radians(-30), math.radians(-8), False),
    "ankle_stop_k": (300.0, 5000.0, True),  # N m/rad
    "ankle_stop_c": (1.0, 50.0, True),      # N m s/rad
    "release_ankle": (math.radians(-20), math.radians(5), False),
    "c2_top_x": (-0.10, 0.02, False),       # m, thigh frame
    "c2_top_z": (-0.40, -0.22, False),
    "c2_rest": (0.45, 0.62, False),         # m
    "rail_z": (-0.06, 0.0, False),
    "rail_damping": (20.0, 1000.0, True),   # N s/m
    "c2_k_low": (1e3, 3e4, True),           # N/m (the paper's k0)
    "c2_k1": (3e3, 5e4, True),              # N/m
    "c3_k": (4e4, 4e5, True),               # N/m
    "cl_k": (30.0, 800.0, True),            # N m/rad
    "hip_kp": (300.0, 2000.0, True),        # N m/rad
    "hip_kd": (20.0, 150.0, True),          # N m s/rad
    "sound_kz": (1e3, 3e4, True),           # N/m
    "sound_cz": (200.0, 5000.0, True),      # N s/m
}


def read_params(text):
    out = {}
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            name, value = line.split()[:2]
            out[name] = float(value)
    return out


def to_unit(name, v):
    lo, hi, log = BOX[name]
    v = min(max(v, lo), hi)
    return (math.log(v / lo) / math.log(hi / lo)) if log else (v - lo) / (hi - lo)


def from_unit(name, u):
    lo, hi, log = BOX[name]
    u = min(max(u, 0.0), 1.0)
    return lo * math.exp(u * math.log(hi / lo)) if log else lo + u * (hi - lo)


def write_params(path, params, header=()):
    with open(path, "w") as f:
        for h in header:
            f.write("# %s\n" % h)
        for name, v in params.items():
            f.write("%s %.17g\n" % (name, v))


def evaluate(args):
    """One candidate: its full parameter set to a file, the example's search cost."""
    params, strides = args
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        path = f.name
    try:
        write_params(path, params)
        out = subprocess.run([EXAMPLE, "--cost", "--params", path, "--strides", str(strides)],
                             capture_output=True, text=True, cwd=ROOT, timeout=600).stdout
    finally:
        os.unlink(path)
    for line in out.splitlines():
        if line.startswith("search_cost = "):
            return float(line.split()[2])
    return 1e4  # a run that did not report: as bad as a search can see


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--start", help="a parameter file to start from (default: the example's)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sigma", type=float, default=0.15, help="step in the unit box")
    ap.add_argument("--generations", type=int, default=60)
    ap.add_argument("--pop", type=int, default=14)
    ap.add_argument("--pool", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--strides", type=int, default=10)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "walkmech_params.txt"))
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    if a.quick:
        a.generations, a.pop, a.strides = 2, 4, 2
    if not os.path.exists(EXAMPLE):
        sys.exit("walkmech_search.py: %s is missing: run `make examples`" % EXAMPLE)
    try:
        from cmaes import CMA
    except ImportError:
        sys.exit("walkmech_search.py: needs cmaes (Debian's python3-cmaes: apt-get install python3-cmaes)")
    cmd = [EXAMPLE, "--list"] + (["--params", a.start] if a.start else [])
    start = read_params(subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, check=True).stdout)
    names = list(BOX)
    x0 = np.array([to_unit(n, start[n]) for n in names])
    opt = CMA(mean=x0, sigma=a.sigma, bounds=np.array([[0.0, 1.0]] * len(names)), seed=a.seed,
              population_size=a.pop)

    def full(x):
        p = dict(start)
        p.update({n: from_unit(n, u) for n, u in zip(names, x)})
        return p

    t0 = time.time()
    start_cost = evaluate((start, a.strides))
    best_cost, best = start_cost, dict(start)
    print("start: search cost %.4f on %d strides" % (start_cost, a.strides), flush=True)
    evaluations = 1
    with multiprocessing.Pool(a.pool) as pool:
        for g in range(a.generations):
            xs = [opt.ask() for _ in range(opt.population_size)]
            costs = pool.map(evaluate, [(full(x), a.strides) for x in xs])
            evaluations += len(xs)
            opt.tell(list(zip(xs, costs)))
            i = int(np.argmin(costs))
            if costs[i] < best_cost:
                best_cost, best = costs[i], full(xs[i])
            print("generation %3d  best %.4f  median %.4f  sigma %.4f" % (g + 1, best_cost, float(np.median(costs)),
                                                                     opt._sigma), flush=True)
            # the best so far, each generation (a long search stopped early keeps it)
            write_params(a.out, best, ["the best after generation %d of examples/python/walkmech_search.py: search cost %.4f"
                                       % (g + 1, best_cost)])
    elapsed = time.time() - t0
    header = ["written by examples/python/walkmech_search.py (CMA-ES, python3-cmaes) on %s:" %
              datetime.date.today().isoformat(),
              "  --seed %d --sigma %g --generations %d --pop %d --strides %d%s (%d evaluations in %.0f s)" %
              (a.seed, a.sigma, a.generations, a.pop, a.strides, " --start " + a.start if a.start else "",
               evaluations, elapsed),
              "read by examples/walkmech_stride.c --params; a walk of %d strides: search cost %.4f" % (a.strides, best_cost)]
    write_params(a.out, best, header)
    print("start_cost = %.4f" % start_cost)
    print("best_cost = %.4f" % best_cost)
    print("evaluations = %d" % evaluations)
    print("elapsed_s = %.0f s" % elapsed)
    print("written = %s" % a.out)


if __name__ == "__main__":
    main()
