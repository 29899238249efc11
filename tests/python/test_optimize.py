"""Tests of the optimisation tooling (python/walkmech/optimize.py) on the biped's flat cost
(wm_biped_problem_cost): the C cost against eq 5 computed here from the run's own record and the
references; a known optimum (the gains that made a recorded trajectory cost exactly 0 and
CMA-ES finds them from elsewhere); a cost served over a pipe (ProgramCost), serially and over a
pool; determinism (the same seed gives the same generations
serially and over a process pool, and, with --mpi under mpirun, over MPI ranks); the parameter
file's round trip.

Usage: test_optimize.py [--mpi]      Ends with "N passed, M failed" (rank 0 under MPI).
"""
import math
import os
import sys
import tempfile

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "python"))
import walkmech  # noqa: E402
from walkmech import optimize  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import check, done  # noqa: E402


def flight_spec():
    """The biped 2 m up and moving, its joints on springs and dampers pulling to offsets: no
    contact, a smooth, cheap run; the right knee's gains are the parameters."""
    wm = walkmech.load()
    y = wm.reals(wm.WM_BIPED_STATES)
    wm.check(wm.wm_biped_stand(wm.wm_biped_default(), 0.0, y))
    y0 = list(y)
    y0[1] += 2.0
    dof = wm.WM_BIPED_DOF
    y0[dof], y0[dof + 1], y0[dof + 2] = 1.2, 0.5, 0.4
    gains = {g: (200.0, 2.0) for g in range(6)}
    gains[6] = (0.0, 0.0)
    refs = {g: (0.3 * (1 if g % 2 else -1), 2 * math.pi, [0.1], [0.05]) for g in range(6)}
    return {"gains": gains, "free": [1], "refs": refs, "y0": y0, "duration": 0.3, "h": 2e-4,
            "n_samples": 30, "ranges": [1.0] * 6 + [0.0], "target": None}


TRUE = np.array([math.log10(300.0), math.log10(5.0)])

spec = flight_spec()
cost = optimize.BipedTrackingCost(spec)
mpi = "--mpi" in sys.argv

if mpi:
    from mpi4py import MPI
    comm = MPI.COMM_WORLD
    record = []
    cost(TRUE, record)
    spec["target"] = record
    target_cost = optimize.BipedTrackingCost(spec)
    ev = optimize.MPIEvaluator(target_cost, comm)
    if ev.rank == 0:
        a = optimize.minimize(ev, [2.0, 0.0], 0.3, seed=3, generations=5, log=None)
        ev.stop()
        b = optimize.minimize(optimize.SerialEvaluator(target_cost), [2.0, 0.0], 0.3, seed=3,
                              generations=5, log=None)
        check(a.history and [h[:4] for h in a.history] == [h[:4] for h in b.history],
              "MPI over %d ranks gives the serial run's generations" % ev.size)
        check(ev.size >= 2, "more than one rank")
        done()
    ev.serve()
    sys.exit(0)

# the C cost is eq 5 averaged over the samples: recompute it from the run's record
record = []
c = cost(TRUE, record)
wm = walkmech.load()
times = [spec["duration"] * (i + 1) / spec["n_samples"] for i in range(spec["n_samples"])]
by_hand = 0.0
for t, row in zip(times, record):
    for g in range(6):
        a0, w, a, b = spec["refs"][g]
        ref = a0 + a[0] * math.cos(w * t) + b[0] * math.sin(w * t)
        by_hand += ((ref - row[g]) / spec["ranges"][g]) ** 2
by_hand /= spec["n_samples"]
check(len(record) == 30 and abs(c - by_hand) <= 1e-12 * max(1.0, by_hand),
      "C cost %.17g equals eq 5 from the record %.17g" % (c, by_hand))
check(c > 1e-4, "the references are not met by the springs (cost %.3g)" % c)

# the known optimum: the recorded trajectory costs 0 at the gains that made it
spec["target"] = record
target_cost = optimize.BipedTrackingCost(spec)
check(target_cost(TRUE) == 0.0, "the recorded trajectory costs 0 at its gains")
check(target_cost(TRUE + 0.05) > 1e-6, "and more elsewhere")

# CMA-ES finds it from elsewhere
res = optimize.minimize(optimize.SerialEvaluator(target_cost), [2.0, 0.0], 0.3, seed=1,
                        generations=80, log=None, cost_tol=1e-14)
err = np.abs(res.x - TRUE)
check(err.max() < 0.005, "CMA-ES recovers log10 (kp, kd) = %s: found %s in %d generations"
      % (TRUE, res.x, res.generations))
gains = target_cost.gains(res.x)
check(abs(gains[0] / 300.0 - 1) < 0.012 and abs(gains[1] / 5.0 - 1) < 0.012,
      "the gains within 1.2 %%: %s" % gains)

# determinism: serially and over a pool, the same generations for the same seed
a = optimize.minimize(optimize.SerialEvaluator(target_cost), [2.0, 0.0], 0.3, seed=7,
                      generations=4, log=None)
pool = optimize.PoolEvaluator(target_cost, 2)
b = optimize.minimize(pool, [2.0, 0.0], 0.3, seed=7, generations=4, log=None)
pool.close()
check([h[:4] for h in a.history] == [h[:4] for h in b.history],
      "a process pool gives the serial run's generations")
lines = []
optimize.minimize(optimize.SerialEvaluator(target_cost), [2.0, 0.0], 0.3, seed=7, generations=2,
                  log=lines.append)
check(len(lines) == 2 and "best" in lines[0] and "evaluations/s" in lines[0],
      "a progress line per generation")
# the checkpoint: each new best, falling, the last of them the result's (cost and point)
bests = []
r = optimize.minimize(optimize.SerialEvaluator(target_cost), [2.0, 0.0], 0.3, seed=7, generations=4,
                      log=None, on_best=lambda x, f: bests.append((np.array(x), f)))
check(len(bests) >= 1 and all(b[1] < a[1] for a, b in zip(bests, bests[1:])) and
      bests[-1][1] == r.cost and np.array_equal(bests[-1][0], r.x) and
      target_cost(bests[-1][0]) == r.cost, "on_best sees each new best, the last the result's")

# a cost served by a program over a pipe (ProgramCost): a Python server answers x0^2 + x1^2
# and its line count
SERVER = ("import sys\nn = 0\nwhile True:\n    line = sys.stdin.readline()\n    if not line: break\n"
          "    n += 1\n    a, b = map(float, line.split())\n    print(a * a + b * b, n, flush=True)\n")
served = optimize.ProgramCost([sys.executable, "-c", SERVER])
check(served([3.0, 4.0]) == 25.0 and served.answer([1.0, 2.0]) == [5.0, 2.0],
      "ProgramCost: 3^2 + 4^2 = 25, then 1 + 4 = 5 on the same server (its 2nd line)")
pool = optimize.PoolEvaluator(served, 2)
check(pool([[1.0, 1.0], [2.0, 0.0], [0.0, 3.0]]) == [2.0, 4.0, 9.0],
      "ProgramCost over a process pool (a server per worker)")
pool.close()

# the parameter file
path = os.path.join(tempfile.mkdtemp(), "best.txt")
optimize.write_parameters(path, ["kp_knee_r", "kd_knee_r"], gains)
back = optimize.read_parameters(path)
check([n for n, _ in back] == ["kp_knee_r", "kd_knee_r"] and
      all(v == g for (_, v), g in zip(back, gains)), "parameters round trip")

# the reflex walker in this process (WalkerCost: wm_walker_run through the shared object) gives
# the C program's answer to the digit: the amputee's shipped parameters over two terrains, by
# distance, a 1 s run, against `reflex_walker --cost 1` (examples/reflex_walker.c's server)
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
program = os.path.join(ROOT, "build", "examples", "reflex_walker")
shipped = os.path.join(ROOT, "data", "amputee_params.txt")
inproc = optimize.WalkerCost(optimize.read_parameters(shipped), amputee=True, duration=1.0,
                             by_distance=True, terrains=2)
x = inproc.start()
check(len(x) == 44 and inproc.names()[31] == "p_kp", "the amputee's 44 parameters, named")
if os.path.exists(program):
    server = optimize.ProgramCost([program, "--amputee", "--params", shipped, "--cost", "1",
                                   "--by-distance", "--terrains", "2"])
    a, b = inproc.answer(x), server.answer(x)
    check(abs(a[0] - b[0]) <= 1e-12 * abs(b[0]) and abs(a[1] - b[1]) < 1e-5 and abs(a[2] - b[2]) < 1e-5,
          "WalkerCost %r = reflex_walker --cost %r" % (a, b))
    x[1] += 0.01
    a, b = inproc.answer(x), server.answer(x)
    check(abs(a[0] - b[0]) <= 1e-12 * abs(b[0]), "and after a change of g_sol (%r, %r)" % (a[0], b[0]))
else:
    print("SKIP WalkerCost against reflex_walker --cost: make build/examples/reflex_walker")
check(inproc.answer([float("nan")] * 44)[0] == 1e7, "a vector the check refuses costs 1e7")

# the amputee with WalkMECH in place of the 3R60 (wm_walker_use_walkmech): the same answer in
# this process as from the C program, a 1 s run
wm_amp = optimize.WalkerCost(optimize.read_parameters(shipped), walkmech=True, duration=1.0)
x = wm_amp.start()
check(len(x) == 44, "the WalkMECH amputee's 44 parameters")
if os.path.exists(program):
    server = optimize.ProgramCost([program, "--walkmech", "--params", shipped, "--cost", "1"])
    a, b = wm_amp.answer(x), server.answer(x)
    check(abs(a[0] - b[0]) <= 1e-12 * abs(b[0]) and abs(a[1] - b[1]) < 1e-5,
          "WalkerCost walkmech %r = reflex_walker --walkmech --cost %r" % (a, b))
try:
    optimize.WalkerCost(None, walkmech=True, cmg=True)
    check(False, "walkmech with the CMG is refused")
except ValueError:
    check(True, "walkmech with the CMG is refused")

# the gait-quality term by hand: a per-stride peak of 2.5 BW (the whole run's 9: a start's
# landing, not a stride's, is not charged), a 12 deg lean, 4 deg of toe-off plantarflexion, a
# 45 deg swing knee, stances peaking at 2 BW on average: ((2.5 - 1.5) / 0.5)^2 + ((2 - 1.5) /
# 0.5)^2 + (2 / 5)^2 + (6 / 5)^2 + (5 / 10)^2 = 4 + 1 + 0.16 + 1.44 + 0.25; inside every band 0;
# no measured stride: the whole run's GRF term + 3
wm = walkmech.load()
r = wm.wm_walker_result()
deg = math.pi / 180.0
r.peak_force_bw, r.trunk_lean_mean, r.toe_off_ankle, r.swing_knee_peak = 9.0, 12 * deg, -4 * deg, 45 * deg
r.stance_peak_force_mean, r.stance_peak_force_max = 2.0, 2.5
r.quality_samples = r.quality_toe_offs = r.quality_swings = 1
check(abs(optimize.gait_penalty(r) - 6.85) < 1e-12, "gait_penalty by hand: %r" % optimize.gait_penalty(r))
r.peak_force_bw, r.trunk_lean_mean, r.toe_off_ankle, r.swing_knee_peak = 1.2, 5 * deg, -15 * deg, 60 * deg
r.stance_peak_force_mean, r.stance_peak_force_max = 1.1, 1.4
check(optimize.gait_penalty(r) == 0.0, "gait_penalty inside the bands")
r.quality_swings = 0
check(optimize.gait_penalty(r) == 3.0, "gait_penalty of a run with no measured stride")
r.peak_force_bw = 2.0
check(abs(optimize.gait_penalty(r) - 4.0) < 1e-12, "and its whole-run GRF term: (0.5 / 0.5)^2 + 3")

# the WalkMECH device's term by hand: a stance knee of 12 deg is 10 over the 2 deg goal,
# (10 / 5)^2 = 4, and 3 contacts in swing over 4 push-offs 4 * 3 / 4 = 3; 1.5 deg without
# contacts is within the goals, 0; no push-off measured: 100
r.walkmech_pushoffs, r.walkmech_stance_knee_max, r.walkmech_swing_contacts = 4, 12 * deg, 3
check(abs(optimize.device_penalty(r) - 7.0) < 1e-12, "device_penalty by hand: %r" % optimize.device_penalty(r))
r.walkmech_stance_knee_max, r.walkmech_swing_contacts = 1.5 * deg, 0
check(optimize.device_penalty(r) == 0.0, "device_penalty within 2 deg")
r.walkmech_pushoffs = 0
check(optimize.device_penalty(r) == 100.0, "device_penalty of a run without a push-off")
# the speed term by hand: 1.17 m/s against 1.2 is 0.03 short, (0.03 / 0.01)^2 = 9; above, 0
r.speed = 1.17
check(abs(optimize.speed_penalty(r, 1.2) - 9.0) < 1e-9, "speed_penalty by hand: %r" % optimize.speed_penalty(r, 1.2))
r.speed = 1.25
check(optimize.speed_penalty(r, 1.2) == 0.0, "speed_penalty at or above v_ref")
try:
    optimize.WalkerCost(None, device=1.0)
    check(False, "the device term without walkmech is refused")
except ValueError:
    check(True, "the device term without walkmech is refused")
# both terms added to eq 3 in WalkerCost: the same run's cost with them is eq 3 plus each weight
# times its term of that run's result
c0 = optimize.WalkerCost(None, walkmech=True, duration=1.0)
c1 = optimize.WalkerCost(None, walkmech=True, duration=1.0, device=0.5, speed=0.25)
x0 = c0.start()
j0, j1 = c0(x0), c1(x0)
res = c1._built[4]
want = j0 + 0.5 * optimize.device_penalty(res) + 0.25 * optimize.speed_penalty(res, c1._built[1].v_ref)
check(abs(j1 - want) <= 1e-12 * abs(want) and j1 > j0, "WalkerCost adds the device and speed terms: %r %r" % (j1, want))

done()
