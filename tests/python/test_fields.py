"""Every parameter struct's check against every field (walkmech.h's Checks promise: "every
parameter struct has *_check(), which rejects NaN and +-Inf in every field (unused array entries
too)"), through the shared object's own description of its structs.

For each WM_API wm_status wm_<name>_check(const T *) and each valid T the library makes (its
wm_<name>_default: without arguments, in place, or with an enumerator, each result kept when
its check passes): every wm_real leaf (nested structs and every array element included) set to
NaN, +Inf and -Inf must be refused (and -1, 0 and 1e30 answered somehow); every integer leaf set to INT_MIN, -1, a large count and
INT_MAX must give some status without a crash (run under the sanitizers by the caller when it
wants). Usage: test_fields.py LIBRARY.so; ends with "N passed, M failed".
"""
import ctypes
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import walkmech  # noqa: E402

passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAILED: " + what)


def leaves(cls, offset=0, path=""):
    """(path, offset, ctypes scalar type) of every scalar inside a struct type."""
    if issubclass(cls, ctypes.Structure):
        for name, t in cls._fields_:
            for leaf in leaves(t, offset + getattr(cls, name).offset, path + "." + name):
                yield leaf
    elif issubclass(cls, ctypes.Array):
        size = ctypes.sizeof(cls._type_)
        for i in range(cls._length_):
            for leaf in leaves(cls._type_, offset + i * size, "%s[%d]" % (path, i)):
                yield leaf
    else:
        yield path, offset, cls


def valid_instances(wm, base, cls):
    """The instances of cls the library makes whose check passes."""
    fn = wm.functions.get(base + "_default")
    check_fn = wm.functions[base + "_check"]
    made = []
    if fn is None:
        return made
    args = fn.argtypes or []
    if not args and fn.restype is cls:
        made.append(fn())
    elif len(args) == 1 and args[0] is ctypes.POINTER(cls):
        obj = cls()
        fn(obj)
        made.append(obj)
    elif len(args) == 1 and fn.restype is cls and args[0] in (ctypes.c_int32, ctypes.c_int, ctypes.c_uint32):
        for k in range(0, 16):  # the enumerators (an unknown one gives a struct its check refuses)
            made.append(fn(k))
    return [m for m in made if check_fn(m) == wm.WM_OK]


_keep = []  # the caller-owned arrays the structs made by hand point to


def made_by_hand(wm):
    """The structs no default makes: a body, a two-body multibody, a keyframe profile, two
    biquads; and an attack on the arrays the multibody and the profile point to."""
    made = [wm.wm_body_t(3.0, 0.05, 0.2)]
    bodies = (wm.wm_mb_body_t * 2)()
    for i, b in enumerate(bodies):
        b.parent, b.mass, b.inertia = i - 1, 3.0, 0.05
        b.joint.z, b.com.z = (0.0 if i == 0 else -0.4), -0.2
    mb = wm.wm_mb_default()
    mb.n, mb.body = 2, ctypes.cast(bodies, type(mb.body))
    check(wm.wm_mb_check(mb) == wm.WM_OK, "a two-body multibody passes its check")
    t, y = wm.reals([0.0, 0.5, 1.0]), wm.reals([0.0, 1.0, 0.0])
    prof = wm.wm_profile_make(t, y, 3)
    check(wm.wm_profile_check(prof) == wm.WM_OK, "a three-keyframe profile passes its check")
    _keep.extend([bodies, t, y])
    made += [mb, prof]
    for make in (wm.wm_biquad_lowpass, wm.wm_biquad_highpass):
        f = wm.wm_biquad_t()
        check(make(20.0, 1000.0, f) == wm.WM_OK, "a 20 Hz biquad at 1 kHz")
        made.append(f)
    # what the multibody and the profile point to is part of what their checks guard
    for i in range(2):
        for path, off, tp in leaves(wm.wm_mb_body_t):
            if tp is not wm.real_type:
                continue
            where = ctypes.addressof(bodies[i]) + off
            keep = tp.from_address(where).value
            tp.from_address(where).value = float("nan")
            check(wm.wm_mb_check(mb) != wm.WM_OK, "wm_mb_check: body[%d]%s = nan passes" % (i, path))
            tp.from_address(where).value = keep
    for arr, label in ((t, "t"), (y, "y")):
        for i in range(3):
            keep, arr[i] = arr[i], float("nan")
            check(wm.wm_profile_check(prof) != wm.WM_OK, "wm_profile_check: %s[%d] = nan passes" % (label, i))
            arr[i] = keep
    # the simulations, which hold pointers to a model and a knee (and the biped's scratch): valid
    # ones, so that the attack reaches past their NULL checks into the whole bodies
    plat, knee = wm.wm_platform_default(), wm.wm_knee_default(wm.WM_KNEE_SPRING)
    biped, work = wm.wm_biped_default(), wm.wm_biped_work()
    swing, atk = wm.wm_swing_leg_default(), wm.wm_knee_default(wm.WM_KNEE_ATK)
    _keep.extend([plat, knee, biped, work, swing, atk])
    ps = wm.wm_platform_sim()
    ps.model, ps.knee = ctypes.pointer(plat), ctypes.pointer(knee)
    ps.knee_state = wm.wm_knee_state_init()
    bs = wm.wm_biped_sim()
    bs.model, bs.work = ctypes.pointer(biped), ctypes.pointer(work)
    bs.knee_state = wm.wm_knee_state_init()
    ss = wm.wm_swing_sim()
    ss.model, ss.knee = ctypes.pointer(swing), ctypes.pointer(atk)
    ss.knee_state = wm.wm_knee_state_init()
    made += [ps, bs, ss]
    bodies[1].parent = 1  # its own parent: a malformed tree is refused, not followed
    check(wm.wm_mb_check(mb) != wm.WM_OK, "wm_mb_check: a body that is its own parent passes")
    bodies[1].parent = 0
    return made


def harvest(wm, obj, cls, found):
    """Adds to found[type] every sub-struct of a valid obj (nested and array members), so that a
    type without a default of its own is attacked where the library's wholes hold it."""
    if issubclass(cls, ctypes.Structure):
        found.setdefault(cls.__name__, [])
        if all(bytes(o) != bytes(obj) for o in found[cls.__name__]):
            found[cls.__name__].append(cls.from_buffer_copy(obj))
        for name, t in cls._fields_:
            harvest(wm, getattr(obj, name), t, found)
    elif issubclass(cls, ctypes.Array) and issubclass(cls._type_, ctypes.Structure):
        for v in obj:
            harvest(wm, v, cls._type_, found)


def attack(wm, name, cls, obj):
    check_fn = wm.functions[name]
    raw = ctypes.string_at(ctypes.addressof(obj), ctypes.sizeof(cls))
    real = wm.real_type
    n_real = 0
    for path, off, t in leaves(cls):
        trial = cls.from_buffer_copy(raw)
        where = ctypes.addressof(trial) + off
        if t is real:
            n_real += 1
            for bad in (float("nan"), float("inf"), float("-inf")):
                t.from_address(where).value = bad
                st = check_fn(trial)
                check(st != wm.WM_OK, "%s: %s%s = %r passes (status %d)" % (name, cls.__name__, path, bad, st))
            for odd in (-1.0, 0.0, 1e30):  # out of many a domain: any answer, no crash
                t.from_address(where).value = odd
                check_fn(trial)
        elif t in (ctypes.c_int32, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_uint64):
            for bad in (-2 ** 31, -1, 0, 1, 2, 3, 1 << 20, 2 ** 31 - 1):  # and the small kinds and counts
                if t in (ctypes.c_uint32, ctypes.c_uint64) and bad < 0:
                    continue
                t.from_address(where).value = bad
                check_fn(trial)  # any answer, no crash
            check(True, "")
    return n_real


def valid_structs(wm):
    """Every valid instance the library makes of every struct (name -> list), from the defaults,
    the muscle table, the structs made by hand and the wholes holding them."""
    checks = sorted(n for n in wm.functions if n.endswith("_check") and not n.startswith("wm_ffi_"))
    found = {}
    for name in checks:
        fn = wm.functions[name]
        if len(fn.argtypes) == 1 and hasattr(fn.argtypes[0], "_type_"):
            for obj in valid_instances(wm, name[:-len("_check")], fn.argtypes[0]._type_):
                harvest(wm, obj, fn.argtypes[0]._type_, found)
    for k in range(0, 16):
        p = wm.wm_muscle_params(k)
        if p:
            harvest(wm, p.contents, type(p.contents), found)
    for v in made_by_hand(wm):
        harvest(wm, v, type(v), found)
    return found


def load():
    return walkmech.load(sys.argv[1], real="float" if "float" in os.path.basename(sys.argv[1]) else "double")


def main():
    wm = load()
    checks = sorted(n for n in wm.functions if n.endswith("_check") and not n.startswith("wm_ffi_"))
    untested = []
    found = {}  # every valid instance of every struct, from the defaults and the wholes holding them
    for name in checks:
        fn = wm.functions[name]
        if len(fn.argtypes) == 1 and hasattr(fn.argtypes[0], "_type_"):
            for obj in valid_instances(wm, name[:-len("_check")], fn.argtypes[0]._type_):
                harvest(wm, obj, fn.argtypes[0]._type_, found)
    for k in range(0, 16):  # the muscle table (wm_muscle_params returns a pointer into it)
        p = wm.wm_muscle_params(k)
        if p:
            harvest(wm, p.contents, type(p.contents), found)
    for v in made_by_hand(wm):
        harvest(wm, v, type(v), found)
    for name in checks:
        fn = wm.functions[name]
        if len(fn.argtypes) != 1 or not hasattr(fn.argtypes[0], "_type_"):
            untested.append(name + " (not a check of one struct)")
            continue
        cls = fn.argtypes[0]._type_
        objs = [o for o in found.get(cls.__name__, []) if fn(o) == wm.WM_OK][:8]
        if not objs:
            untested.append(name)
            continue
        for obj in objs:
            attack(wm, name, cls, obj)
        check(check_fn_null_ok(wm, name), name + "(NULL) is WM_EINVAL")
    print("structs checked field by field: %d of %d checks (no valid instance from a default: %s)"
          % (len(checks) - len(untested), len(checks), ", ".join(untested) or "none"))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


def check_fn_null_ok(wm, name):
    return wm.functions[name](None) == wm.WM_EINVAL


if __name__ == "__main__":
    sys.exit(main())
