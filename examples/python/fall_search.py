"""fall_search.py - CMA-ES for the CMG's fall-prevention gains on a trip scan (Timmers sec II-E).

Timmers ("Simulating gait with the 3R60 knee prosthesis and a control moment gyroscope", MSc
thesis, TU Delft, 2020) keeps his amputee's reflex gains and optimises only the fall
controller's with CMA-ES, on eq 3 with its Delta H term (Table I: epsilon 15), sampled at
1 kHz. This script does that on the library's amputee with the CMG: each candidate is the
mean of `wm_walker_fall_cost` over the trips of a scan (the intact foot tripped at four phases
of six swings, each trip branched from a checkpoint of one run: `reflex_walker --cmg --trip T
--fall-serve`), and the search moves D-11's six printed gains (kps, kpe, kpa, kpad,
alpha_ref_t, leg_clearance) and our two unprinted ones (delta_alpha, alpha_dot_max) in a box
scaled to [0, 1] (logarithmically for the gains). Timmers's seventh searched gain is the
filter coefficient of his leg angle's derivative (RlegAngleFilter, 5966 1/s in his
CMGGains_tripprevent.mat: a 0.17 ms lag); the library takes the rate from the state, so it has
none. CMA-ES is python3-cmaes.

Usage: python3 examples/python/fall_search.py [--trip T] [--gamma0 DEG] [--seed K] [--sigma S]
           [--generations G] [--pop N] [--pool P] [--out FILE] [--quick]
  (needs build/examples/reflex_walker: `make examples`; the scan's trips from the intact foot's
  first swing after T s (3); writes the best gains, with a header saying how they were found,
  to FILE, by default build/fall_gains.txt: data/ is never written unless --out names it;
  --quick: one generation of four, for make test)
Ends with summary lines `name = value unit`.
"""
import argparse
import datetime
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
EXAMPLE = os.path.join(ROOT, "build", "examples", "reflex_walker")

from walkmech import optimize  # noqa: E402

# name: (printed or our value, low, high, log scale): the box is ours, two decades about each
# printed gain (Timmers App. D-2), a plausible range for the angles and lengths
GAINS = [
    ("kps", 2299.0, 20.0, 2e5, True),          # N m/rad
    ("kpe", 834.0, 8.0, 8e4, True),            # N
    ("kpa", 0.006, 6e-5, 0.6, True),           # N m/rad
    ("kpad", 4.7e5, 4.7e3, 4.7e7, True),       # N m s/rad
    ("alpha_ref_t", math.radians(26.6), -0.5, 1.0, False),  # rad (26.6 read as degrees: errata 8)
    ("leg_clearance", 1.70, 0.6, 2.0, False),  # m
    ("delta_alpha", math.radians(5.0), 0.005, 0.5, True),  # rad (ours)
    ("alpha_dot_max", 3.0, 0.3, 30.0, True),   # rad/s (ours)
]


def to_unit(values):
    out = []
    for (name, _, lo, hi, log), v in zip(GAINS, values):
        if log:
            out.append((math.log(v) - math.log(lo)) / (math.log(hi) - math.log(lo)))
        else:
            out.append((v - lo) / (hi - lo))
    return out


def from_unit(u):
    out = []
    for (name, _, lo, hi, log), x in zip(GAINS, u):
        x = min(max(float(x), 0.0), 1.0)
        out.append(math.exp(math.log(lo) + x * (math.log(hi) - math.log(lo))) if log else lo + x * (hi - lo))
    return out


class FallCost(object):
    """The scan's mean fall cost of the gains at unit point u (a server per process)."""

    def __init__(self, t_trip, gamma0=None):
        argv = [EXAMPLE, "--cmg", "--trip", str(t_trip), "--fall-serve"]
        if gamma0 is not None:
            argv += ["--gamma0", str(gamma0)]
        self.server = optimize.ProgramCost(argv)

    def __call__(self, u):
        return self.server(from_unit(u))

    def answer(self, u):
        return self.server.answer(from_unit(u))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trip", type=float, default=3.0, help="the scan's first swing after T s")
    ap.add_argument("--gamma0", type=float, default=None,
                    help="the gimbal's neutral angle, deg (default Timmers's -70)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--sigma", type=float, default=0.2, help="CMA-ES step in the unit box")
    ap.add_argument("--generations", type=int, default=12)
    ap.add_argument("--pop", type=int, default=10)
    ap.add_argument("--pool", type=int, default=2, help="processes (a server each)")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "fall_gains.txt"))
    ap.add_argument("--quick", action="store_true", help="one generation of four (make test)")
    args = ap.parse_args()
    if not os.path.exists(EXAMPLE):
        sys.exit("fall_search.py: %s is missing (make examples)" % EXAMPLE)
    if args.quick:
        args.generations, args.pop = 1, 4
    cost = FallCost(args.trip, args.gamma0)
    printed = [g[1] for g in GAINS]
    start = cost.answer(to_unit(printed))
    print("the printed gains: cost %.6g, %d of %d trips recovered" % (start[0], start[1], start[2]))
    evaluator = (optimize.PoolEvaluator(cost, args.pool) if args.pool > 1
                 else optimize.SerialEvaluator(cost))
    t0 = time.perf_counter()
    try:
        res = optimize.minimize(evaluator, to_unit(printed), args.sigma, seed=args.seed,
                                population=args.pop, generations=args.generations,
                                bounds=[[0.0, 1.0]] * len(GAINS))
    finally:
        if hasattr(evaluator, "close"):
            evaluator.close()
    wall = time.perf_counter() - t0
    best = from_unit(res.x)
    found = cost.answer(res.x)
    if found[0] > start[0]:  # nothing better than the printed gains: keep them
        best, found = printed, start
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    header = ("written by examples/python/fall_search.py (CMA-ES, python3-cmaes) on %s:\n"
              "  --trip %g%s --seed %d --sigma %g --generations %d --pop %d, from Timmers's printed fall gains\n"
              "  (%d evaluations in %.0f s) on the trip scan of data/amputee_cmg_params.txt's walker;\n"
              "the scan's mean eq 3 with Delta H (wm_walker_fall_cost): %.6g (printed gains %.6g),\n"
              "recovered %d of %d trips (printed gains %d); read by reflex_walker --fall-gains"
              % (datetime.date.today().isoformat(), args.trip,
                 "" if args.gamma0 is None else " --gamma0 %g" % args.gamma0, args.seed, args.sigma, res.generations,
                 args.pop, res.evaluations, wall, found[0], start[0], int(found[1]), int(found[2]),
                 int(start[1])))
    optimize.write_parameters(args.out, [g[0] for g in GAINS], best, header)
    print("wrote %s" % args.out)
    print("fall_search_cost = %.6g" % found[0])
    print("fall_search_printed_cost = %.6g" % start[0])
    print("fall_search_recovered = %d" % int(found[1]))
    print("fall_search_printed_recovered = %d" % int(start[1]))
    print("fall_search_trips = %d" % int(found[2]))
    print("fall_search_evaluations = %d" % res.evaluations)
    print("fall_search_wall_s = %.1f s" % wall)


if __name__ == "__main__":
    main()
