"""CMA-ES over walkmech's flat cost entry points, a generation's evaluations in parallel.

The optimiser is Debian's python3-cmaes (cmaes.CMA: Hansen's CMA-ES); nothing here optimises
by hand. What this module adds is the plumbing a simulation study needs:

    from walkmech.optimize import minimize, BipedTrackingCost, PoolEvaluator
    cost = BipedTrackingCost(spec)                 # a picklable problem description
    best = minimize(PoolEvaluator(cost, 2), x0, sigma0=0.3, seed=1, generations=50)

- a cost is a picklable callable of one parameter vector (numpy array) returning a float; the
  C library does the work (wm_biped_problem_cost: one run of the biped and eq 5's cost), so the
  Python side stays thin;
- an evaluator maps a generation's candidates to their costs, in order: SerialEvaluator,
  PoolEvaluator (a process pool on one machine; each worker loads the library once) or
  MPIEvaluator (across machines with mpi4py and Open MPI: `mpirun -np N python3 script.py`;
  rank 0 runs CMA-ES, every rank evaluates its share);
- minimize() prints one progress line per generation (best, median, sigma, evaluations per
  second), keeps the best candidate, and is deterministic for a given seed whatever the
  evaluator (the candidates come from CMA's seeded generator and come back in order);
- ProgramCost(argv) is the cost computed by a C program that serves costs over a pipe (one
  line of numbers in, one line out: e.g. examples/reflex_walker.c's --cost mode), for models
  that live outside the shared object;
- write_parameters()/read_parameters() keep the best vector in a plain text file (one
  "name value" line each) that a C program reads with fscanf.
"""
import math
import os
import sys
import time

import numpy as np

try:
    import cmaes
except ImportError:  # python3-cmaes is optional for the rest of the package
    cmaes = None

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import walkmech  # noqa: E402

__all__ = ["minimize", "SerialEvaluator", "PoolEvaluator", "MPIEvaluator", "BipedTrackingCost",
           "ProgramCost", "write_parameters", "read_parameters"]


class Result(object):
    """The best candidate (x, cost), the generations run and the history of
    (generation, best, median, sigma, evaluations per second)."""

    def __init__(self, x, cost, generations, history, evaluations, wall_s):
        self.x, self.cost, self.generations = x, cost, generations
        self.history, self.evaluations, self.wall_s = history, evaluations, wall_s


def minimize(evaluator, x0, sigma0, seed=1, population=None, generations=100, bounds=None,
             log=print, cost_tol=0.0, on_best=None):
    """CMA-ES from x0 with step sigma0; stops after `generations`, when CMA-ES says so, or when
    the best cost falls to cost_tol. on_best(x, cost), when given, sees each new best (a long
    search's checkpoint). Returns a Result."""
    if cmaes is None:
        raise ImportError("walkmech.optimize needs python3-cmaes (apt-get install python3-cmaes)")
    opt = cmaes.CMA(mean=np.asarray(x0, dtype=float), sigma=float(sigma0), seed=int(seed),
                    population_size=population,
                    bounds=None if bounds is None else np.asarray(bounds, dtype=float))
    best_x, best_f, history, evaluations = None, math.inf, [], 0
    start = time.perf_counter()
    g = 0
    for g in range(1, generations + 1):
        xs = [opt.ask() for _ in range(opt.population_size)]
        t0 = time.perf_counter()
        fs = [float(f) for f in evaluator(xs)]
        rate = len(xs) / max(time.perf_counter() - t0, 1e-12)
        evaluations += len(xs)
        opt.tell(list(zip(xs, fs)))
        k = int(np.argmin(fs))
        if fs[k] < best_f:
            best_x, best_f = np.array(xs[k]), fs[k]
            if on_best:
                on_best(best_x, best_f)
        history.append((g, best_f, float(np.median(fs)), float(opt._sigma), rate))
        if log:
            log("generation %3d  best %.6g  median %.6g  sigma %.3g  %.1f evaluations/s"
                % history[-1])
        if best_f <= cost_tol or opt.should_stop():
            break
    return Result(best_x, best_f, g, history, evaluations, time.perf_counter() - start)


class SerialEvaluator(object):
    def __init__(self, cost):
        self.cost = cost

    def __call__(self, xs):
        return [self.cost(x) for x in xs]


_worker_cost = None


def _worker_init(cost):
    global _worker_cost
    _worker_cost = cost


def _worker_eval(x):
    return _worker_cost(x)


class PoolEvaluator(object):
    """A process pool of `processes` workers (default: every core); the cost is sent once."""

    def __init__(self, cost, processes=None):
        import multiprocessing
        self.pool = multiprocessing.get_context("fork").Pool(processes, _worker_init, (cost,))

    def __call__(self, xs):
        return self.pool.map(_worker_eval, xs)

    def close(self):
        self.pool.close()
        self.pool.join()


class MPIEvaluator(object):
    """Across MPI ranks: every rank builds the same cost; rank 0 calls minimize() with this
    evaluator, the others call serve() and return when rank 0 calls stop()."""

    def __init__(self, cost, comm=None):
        from mpi4py import MPI
        self.comm = comm or MPI.COMM_WORLD
        self.cost = cost
        self.rank, self.size = self.comm.Get_rank(), self.comm.Get_size()

    def _share(self, xs):
        mine = [(i, self.cost(x)) for i, x in enumerate(xs) if i % self.size == self.rank]
        return mine

    def __call__(self, xs):
        xs = self.comm.bcast([np.asarray(x) for x in xs], root=0)
        parts = self.comm.gather(self._share(xs), root=0)
        out = [None] * len(xs)
        for part in parts:
            for i, f in part:
                out[i] = f
        return out

    def serve(self):
        while True:
            xs = self.comm.bcast(None, root=0)
            if xs is None:
                return
            self.comm.gather(self._share(xs), root=0)

    def stop(self):
        self.comm.bcast(None, root=0)


class BipedTrackingCost(object):
    """Eq 5's cost of the biped (wm_biped_problem_cost) for a vector of log10 gains: for each
    free generator in order, (log10 kp, log10 kd). The spec is a plain dict, so the cost
    pickles to pool workers and MPI ranks:
      gains:     {generator index: (kp, kd)} of every generator (the free ones' are replaced)
      free:      generator indices whose gains are the parameters
      refs:      {generator index: (a0, w, [a...], [b...])} Fourier references (rad, of time)
      y0:        the initial state (WM_BIPED_STATES values)
      duration, h, n_samples, ranges (7 values; 0 leaves a coordinate out)
      target:    None (the references) or n_samples x 7 recorded coordinates
      knee:      None, or {"kind": wm_knee_kind, "atk_spring": wm_atk_spring}: a knee of the
                 interface on the right leg (its generator's gains should then be 0); a
                 subclass may change it before each run through self.knee()
      real:      "double" or "float" (the library's build)
      model:     "default" (wm_biped_default: Timmers Table A-1) or "toronto" (wm_biped_toronto:
                 the Toronto MHSc Table 6-1 biped); "default" if absent
      hip_path:  None, or {"x0": m, "vx": m/s, "x": (a0, w, [a...], [b...]), "z": (...)}: the
                 hips driven on that path (wm_biped_hip_path; Toronto MHSc sec 7.1)
    """

    def __init__(self, spec):
        self.spec = spec
        self._built = None
        self._knee = None

    def __getstate__(self):
        return {"spec": self.spec, "_built": None, "_knee": None}

    def _build(self):
        s = self.spec
        wm = walkmech.load(real=s.get("real", "double"))
        models = {"default": wm.wm_biped_default, "toronto": wm.wm_biped_toronto}
        if s.get("model", "default") not in models:
            raise ValueError("unknown biped model %r (default, toronto)" % s.get("model"))
        model = models[s.get("model", "default")]()
        p = wm.wm_biped_problem()
        p.model = walkmech.ctypes.pointer(model)
        p.knee = None
        knee = None
        if s.get("knee") is not None:
            knee = wm.wm_knee_default(int(s["knee"]["kind"]))
            if "atk_spring" in s["knee"]:
                knee.atk = wm.wm_atk_default(int(s["knee"]["atk_spring"]))
            wm.check(wm.wm_knee_check(knee))
            p.knee = walkmech.ctypes.pointer(knee)
        wm.check(wm.wm_biped_tracking_default(p.tracking))
        for g, (kp, kd) in s["gains"].items():
            p.tracking.pd[int(g)].kp, p.tracking.pd[int(g)].kd = kp, kd
        for g, (a0, w, a, b) in s.get("refs", {}).items():
            ref = p.tracking.ref[int(g)]
            ref.a0, ref.w, ref.n = a0, w, len(a)
            for i in range(len(a)):
                ref.a[i], ref.b[i] = a[i], b[i]
        for i, v in enumerate(s["y0"]):
            p.y0[i] = v
        p.duration, p.h, p.n_samples = s["duration"], s["h"], s["n_samples"]
        for i, v in enumerate(s["ranges"]):
            p.range[i] = v
        p.free_gains = sum(1 << int(g) for g in s["free"])
        target = None
        if s.get("target") is not None:
            target = wm.reals([v for row in s["target"] for v in row])
            p.target = walkmech.ctypes.cast(target, type(p.target))
        hip = None
        if s.get("hip_path") is not None:
            h = s["hip_path"]
            hip = wm.wm_biped_hip_path()
            hip.x0, hip.vx = h["x0"], h["vx"]
            for series, (a0, w, a, b) in ((hip.x, h["x"]), (hip.z, h["z"])):
                series.a0, series.w, series.n = a0, w, len(a)
                for i in range(len(a)):
                    series.a[i], series.b[i] = a[i], b[i]
            wm.check(wm.wm_biped_hip_path_check(hip))
            p.hip_path = walkmech.ctypes.pointer(hip)
        work = wm.wm_biped_run_work()
        self._built = (wm, model, p, target, work, hip)
        self._knee = knee
        return self._built

    def knee(self):
        """The knee of the interface on the right leg (None without one), to change in place."""
        if self._built is None:
            self._build()
        return self._knee

    def library(self):
        if self._built is None:
            self._build()
        return self._built[0]

    def n_parameters(self):
        return 2 * len(self.spec["free"])

    def gains(self, x):
        return [10.0 ** float(v) for v in x]

    def __call__(self, x, record=None):
        wm, model, p, target, work, _ = self._built or self._build()
        params = wm.reals(self.gains(x))
        rec = wm.reals(p.n_samples * 7) if record is not None else None
        c = wm.wm_biped_problem_cost(p, params, len(params), work, rec)
        if record is not None:
            record.extend([list(rec[i * 7:(i + 1) * 7]) for i in range(p.n_samples)])
        if c < 0:
            raise ValueError("wm_biped_problem_cost refused the problem (status -1)")
        return c


class WalkerCost(object):
    """Timmers eq 3 of a run of the library's reflex walker (bodies.h), called in this process
    through the shared object (no subprocess): the same answer as `reflex_walker --cost`.

      base:        a list of (name, value) pairs over the published walker (read_parameters
                   of a shipped file), or None for Geyer's published set
      amputee:     Timmers's amputee (wm_walker_amputee); cmg: with his CMG (wm_walker_add_cmg);
                   walkmech: with the WalkMECH leg's device in place of the 3R60
                   (wm_walker_use_walkmech of wm_walkmech_leg_default)
      duration:    s of each run; by_distance: the share not walked measured by distance
      terrains:    the mean over Timmers's terrains 0 .. terrains - 1 (0 flat; 1-3 rough,
                   wm_terrain_rough seed k: 1 cm, a height a metre after the first 10 m flat)
      real:        "double" or "float"
      quality:     the weight of the gait-quality term added to eq 3 (0: eq 3 alone): see
                   gait_penalty
      device:      the weight of the WalkMECH device's term (device_penalty; walkmech only)
      speed:       the weight of the term for the speed short of the walker's v_ref
                   (speed_penalty)
    A vector is wm_walker_params_count numbers (wm_walker_params_set's order). Picklable: each
    process loads the library and builds its walker on first use."""

    def __init__(self, base=None, amputee=False, cmg=False, duration=20.0, by_distance=False,
                 terrains=1, real="double", quality=0.0, walkmech=False, device=0.0,
                 speed=0.0):
        if not 1 <= terrains <= 4:
            raise ValueError("terrains takes 1..4")
        if walkmech and cmg:
            raise ValueError("the CMG rides on the 3R60 amputee: walkmech and cmg exclude each other")
        if device and not walkmech:
            raise ValueError("the device term is the WalkMECH leg's: device needs walkmech")
        self.spec = {"base": list(base or []), "amputee": bool(amputee or cmg or walkmech), "cmg": bool(cmg),
                     "walkmech": bool(walkmech),
                     "duration": float(duration), "by_distance": bool(by_distance),
                     "terrains": int(terrains), "real": real, "quality": float(quality),
                     "device": float(device), "speed": float(speed)}
        self._built = None

    def __getstate__(self):
        return {"spec": self.spec, "_built": None}

    def _build(self):
        s = self.spec
        wm = walkmech.load(real=s["real"])
        ct = walkmech.ctypes
        w = wm.wm_walker_t()
        wm.check(wm.wm_walker_default(ct.byref(w)))
        if s["amputee"]:
            wm.check(wm.wm_walker_amputee(ct.byref(w)))
        if s["cmg"]:
            wm.check(wm.wm_walker_add_cmg(ct.byref(w)))
        if s.get("walkmech"):
            leg = wm.wm_walkmech_leg_default()
            wm.check(wm.wm_walker_use_walkmech(ct.byref(w), ct.byref(leg)))
        for name, v in s["base"]:
            if not wm.wm_walker_param_set_named(ct.byref(w), name.encode(), v):
                raise ValueError("%r is not a parameter of this walker" % name)
        wm.check(wm.wm_walker_check(ct.byref(w)))
        tiles = []
        for k in range(4):
            t = wm.reals(64)
            if k:
                wm.check(wm.wm_terrain_rough(k, 64, 0.01, t))
            tiles.append(t)
        self._built = (wm, w, tiles, wm.wm_walker_work(), wm.wm_walker_result())
        return self._built

    def n_parameters(self):
        wm, w = (self._built or self._build())[:2]
        return wm.wm_walker_params_count(walkmech.ctypes.byref(w))

    def names(self):
        wm = (self._built or self._build())[0]
        return [wm.wm_walker_param_name(i) for i in range(self.n_parameters())]

    def options(self):
        """The base walker's model options, [(name, value)] (wm_walker_option_name)."""
        wm, w = (self._built or self._build())[:2]
        return [(wm.wm_walker_option_name(i), wm.wm_walker_option_get(walkmech.ctypes.byref(w), i))
                for i in range(wm.WM_WALKER_OPTIONS)]

    def start(self):
        """The base walker's parameter vector."""
        wm, w = (self._built or self._build())[:2]
        p = wm.reals(wm.WM_WALKER_PARAMS + wm.WM_WALKER_HIP_GAINS)
        n = wm.wm_walker_params_get(walkmech.ctypes.byref(w), p)
        return [p[i] for i in range(n)]

    def answer(self, x):
        """[cost, the least walked time (s), the least distance (m)] over the terrains, as
        reflex_walker --cost answers (cost 1e7 for a walker its check refuses)."""
        wm, base, tiles, work, res = self._built or self._build()
        ct = walkmech.ctypes
        s = self.spec
        n = wm.wm_walker_params_count(ct.byref(base))
        if len(x) != n:
            raise ValueError("the walker takes %d parameters, not %d" % (n, len(x)))
        w = wm.wm_walker_t()
        ct.pointer(w)[0] = base
        wm.wm_walker_params_set(ct.byref(w), wm.reals([float(v) for v in x]))
        if wm.wm_walker_check(ct.byref(w)) != wm.WM_OK:
            return [1e7, 0.0, 0.0]
        cost, walked, dist = 0.0, 1e300, 1e300
        for k in range(s["terrains"]):
            if k:
                w.body.terrain = ct.cast(tiles[k], type(w.body.terrain))
                w.body.terrain_n, w.body.terrain_flat, w.body.terrain_tile = 64, 10.0, 1.0
            else:
                w.body.terrain = None
            wm.wm_walker_run(ct.byref(w), None, s["duration"], ct.byref(work), ct.byref(res), None, None)
            cost += wm.wm_walker_cost(ct.byref(w), ct.byref(res), s["duration"], int(s["by_distance"])) / s["terrains"]
            if s.get("quality", 0.0) > 0.0:
                cost += s["quality"] * gait_penalty(res) / s["terrains"]
            if s.get("device", 0.0) > 0.0:
                cost += s["device"] * device_penalty(res) / s["terrains"]
            if s.get("speed", 0.0) > 0.0:
                cost += s["speed"] * speed_penalty(res, base.v_ref) / s["terrains"]
            walked, dist = min(walked, res.t_end), min(dist, res.distance)
        return [cost, walked, dist]

    def __call__(self, x):
        return self.answer(x)[0]


def gait_penalty(res):
    """The gait-quality term of a walker run (wm_walker_result), our choice for the searches
    that ask for a human gait (docs/readings.md): the squared excess of each measure over its
    band, each in its own scale,
      ((per-stride peak vertical GRF - 1.5 BW)+ / 0.5 BW)^2 + ((stance peak - 1.5 BW)+ / 0.5 BW)^2
      + ((lean - 10 deg)+ / 5)^2 + ((-lean)+ / 5)^2
      + ((10 deg - toe-off plantarflexion)+ / 5)^2 + ((knee - 75 deg)+ / 10)^2
      + ((50 deg - knee)+ / 10)^2,
    the per-stride peak the largest of the measured stances' (the band; the whole run's when
    no stance was measured), the stance peak each stance's own averaged (a term
    that falls with every softened landing, where the run's peak moves only with the worst),
    lean the mean trunk lean, knee the mean swing knee peak; a run with no measured stride
    (fewer than four steps) gets the lean, toe-off and knee terms at their worst (1 each) plus
    its GRF term. 0 inside every band."""
    deg = 180.0 / math.pi
    pos = lambda x: x if x > 0.0 else 0.0
    if res.quality_samples == 0 or res.quality_toe_offs == 0 or res.quality_swings == 0:
        return (pos(res.peak_force_bw - 1.5) / 0.5) ** 2 + 3.0
    p = (pos(res.stance_peak_force_max - 1.5) / 0.5) ** 2
    lean, toe, knee = res.trunk_lean_mean * deg, -res.toe_off_ankle * deg, res.swing_knee_peak * deg
    p += (pos(res.stance_peak_force_mean - 1.5) / 0.5) ** 2
    return (p + (pos(lean - 10.0) / 5.0) ** 2 + (pos(-lean) / 5.0) ** 2 + (pos(10.0 - toe) / 5.0) ** 2
            + (pos(knee - 75.0) / 10.0) ** 2 + (pos(50.0 - knee) / 10.0) ** 2)


def device_penalty(res):
    """The WalkMECH device's own goals on a walker run (Unal et al.: the stance knee straight in
    hyperextension, the foot clear of the ground in swing; the issue's 2 deg), our choice of
    scales: ((largest prosthetic knee flexion from touchdown to heel-off - 2 deg)+ / 5 deg)^2
    + 4 (the foot's contacts in swing per push-off: a scuff every swing costs as 10 deg of
    excess knee); 0 within the goals. A run without a measured stance (no push-off) gets 100,
    the knee's 52 deg excess."""
    deg = 180.0 / math.pi
    if res.walkmech_pushoffs == 0:
        return 100.0
    return ((max(res.walkmech_stance_knee_max * deg - 2.0, 0.0) / 5.0) ** 2
            + 4.0 * res.walkmech_swing_contacts / res.walkmech_pushoffs)


def speed_penalty(res, v_ref):
    """How far a walker run falls short of the speed v_ref (m/s), our choice of scale for the
    searches that must reach it (eq 3's beta |v - v_ref| trades speed against the cost of
    transport): ((v_ref - speed)+ / 0.01 m/s)^2; 0 at or above v_ref."""
    return (max(v_ref - res.speed, 0.0) / 0.01) ** 2


class ProgramCost(object):
    """The cost computed by a program that serves costs: each parameter vector goes to its
    standard input as one line of numbers, and its answer line's first number is the cost
    (e.g. `reflex_walker --cost 20`). Picklable (only the command line travels); every process
    starts its own server on first use and keeps it."""

    def __init__(self, argv):
        self.argv = list(argv)
        self._proc, self._owner = None, None

    def __getstate__(self):
        return {"argv": self.argv}

    def __setstate__(self, state):
        self.argv, self._proc, self._owner = state["argv"], None, None

    def answer(self, x):
        """The server's whole answer line for x, as floats."""
        import subprocess
        # a forked worker inherits its parent's server with the object: it starts its own
        if self._proc is None or self._owner != os.getpid() or self._proc.poll() is not None:
            self._owner = os.getpid()
            self._proc = subprocess.Popen(self.argv, stdin=subprocess.PIPE,
                                          stdout=subprocess.PIPE, universal_newlines=True,
                                          bufsize=1)
        self._proc.stdin.write(" ".join("%.17g" % float(v) for v in x) + "\n")
        self._proc.stdin.flush()
        line = self._proc.stdout.readline()
        if not line:
            raise RuntimeError("%s stopped answering" % " ".join(self.argv))
        return [float(v) for v in line.split()]

    def __call__(self, x):
        return self.answer(x)[0]


def write_parameters(path, names, values, comment=None):
    """One "name value" line per parameter (%.17g), after an optional "# comment" header;
    read back by read_parameters or a C program's sscanf."""
    with open(path, "w") as f:
        for line in (comment.splitlines() if comment else []):
            f.write("# %s\n" % line)
        for n, v in zip(names, values):
            f.write("%s %.17g\n" % (n, float(v)))


def read_parameters(path):
    out = []
    for line in open(path):
        if line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) == 2:
            out.append((parts[0], float(parts[1])))
    return out
