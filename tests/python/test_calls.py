"""Every public function of the shared object called with hostile arguments (walkmech.h's Promise):
each argument in turn NULL or a struct of zeros (a law is not handed NULL nor a struct its
check refuses, walkmech.h's Status convention: for a law these run alone in a process of their
own and may crash; a status-returning function must answer), NaN, +-Inf, huge, tiny, negative or zero, a count out of range, with every other argument valid (the library's own defaults, caller
buffers of 0.1). Asserted:
  - no crash and no hang (the run ends; a crash names the last call in build/<log>.last);
  - a status-returning function that answers WM_OK from finite arguments leaves every output it
    was handed finite (its non-const real buffers and the real fields of its non-const structs);
  - a value-returning law (a wm_real, or a struct of reals) given finite arguments up to 1e12
    and structs that pass their checks does not return NaN.
Counts stay within the caller's buffers (the buffer is the caller's promise, as for memcpy).
Usage: test_calls.py LIBRARY.so [LAST_CALL_FILE]; ends with "N passed, M failed".
"""
import ctypes
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_fields  # noqa: E402
import walkmech  # noqa: E402

LIBC = ctypes.CDLL(None)
BUFFER = 1 << 13  # reals (or ints) in every caller buffer
STRUCTS = 64      # structs behind every struct pointer
COUNT = 50        # the largest count tried: within every buffer (50 x 50 reals, 64 structs)
LAW_RANGE = 1e12  # a law does not return NaN for arguments up to this size (walkmech.h's Promise)
passed = failed = 0
broken = {}


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        key = what.split(":")[0]
        broken[key] = broken.get(key, 0) + 1
        if broken[key] <= 3:
            print("FAILED: " + what)


def finite(x):
    return not (math.isnan(x) or math.isinf(x))


def real_leaves(obj):
    for path, off, t in test_fields.leaves(type(obj)):
        if t in (ctypes.c_double, ctypes.c_float):
            yield path, t.from_address(ctypes.addressof(obj) + off).value


class Arg(object):
    """One argument: its ctypes value, whether it is finite input, whether it is an output."""

    def __init__(self, value, finite_in=True, output=None, valid=True, in_range=True, may_crash=False):
        self.value, self.finite_in, self.output, self.valid = value, finite_in, output, valid
        self.may_crash = may_crash  # outside a law's contract: run alone, a crash is no finding
        self.in_range = in_range  # within the laws' promise (|x| <= LAW_RANGE)


def main():
    wm = test_fields.load()
    last = sys.argv[2] if len(sys.argv) > 2 else None
    structs = test_fields.valid_structs(wm)
    real = wm.real_type
    n_fn = walkmech._table(wm._dll, "wm_ffi_counts", ctypes.c_ulong, 6)[4]
    decls = {r.name.decode(): (r.ret.decode(), walkmech._split(r.params))
             for r in walkmech._table(wm._dll, "wm_ffi_functions", walkmech._FunctionRow, n_fn)}
    keep = []

    def real_buffer(v=0.1):
        b = (real * BUFFER)(*([v] * 8))
        for i in range(8, BUFFER, 1024):
            b[i] = v
        keep.append(b)
        return b

    def base_arg(t, decl):
        const = "const" in decl
        if t is real:
            return Arg(real(0.3))
        if t in (ctypes.c_int8, ctypes.c_int16, ctypes.c_int32, ctypes.c_int64, ctypes.c_uint32,
                 ctypes.c_ulong, ctypes.c_uint64):
            return Arg(t(1))
        if t is ctypes.c_char_p:
            return Arg(b"g_sol")
        if t is ctypes.c_void_p:
            return Arg(None)
        if isinstance(t, type) and issubclass(t, ctypes.Structure):  # by value
            v = t()
            for path, off, lt in test_fields.leaves(t):
                if lt is real:
                    lt.from_address(ctypes.addressof(v) + off).value = 0.3
            return Arg(v)
        if hasattr(t, "_type_") and not isinstance(t._type_, str):  # pointer
            target = t._type_
            if target is real:
                b = real_buffer()
                return Arg(b, output=None if const else b)
            if target in (ctypes.c_int32, ctypes.c_int):
                b = (target * BUFFER)()
                keep.append(b)
                return Arg(b)
            if isinstance(target, type) and issubclass(target, ctypes.Structure):
                # an array of them: a pointer may be to several (a kinematics record, bodies)
                made = structs.get(target.__name__)
                v = (target * STRUCTS)(*([made[0]] * STRUCTS if made else []))
                keep.append(v)
                return Arg(v, output=None if const else v[0], valid=bool(made))
            return Arg(None)
        return Arg(None)  # callbacks, pointers to pointers: NULL

    def variants(t, decl, base, status_fn):
        if t is real:
            for v in (float("nan"), float("inf"), float("-inf"), 1e300, -1e300, 1e12, -1e12, 1e-300, 0.0, -1.0):
                yield Arg(real(v), finite_in=finite(v) and finite(real(v).value),
                          in_range=abs(v) <= LAW_RANGE)
        elif t in (ctypes.c_int8, ctypes.c_int16, ctypes.c_int32, ctypes.c_int64):
            for v in (-2 ** 31, -1, 0, 2, COUNT):
                yield Arg(t(v))
        elif t in (ctypes.c_uint32, ctypes.c_ulong, ctypes.c_uint64):
            for v in (0, 2, COUNT):
                yield Arg(t(v))
        elif isinstance(t, type) and issubclass(t, ctypes.Structure):
            v = t()
            for path, off, lt in test_fields.leaves(t):
                if lt is real:
                    lt.from_address(ctypes.addressof(v) + off).value = float("nan")
            yield Arg(v, finite_in=False)
        elif hasattr(t, "_type_") and not isinstance(t._type_, str):
            # a law is not handed NULL (walkmech.h's Status convention): for the laws a NULL is
            # tried in a process of its own, for the guards a law may keep; a crash is allowed
            yield Arg(None, may_crash=not status_fn)
            target = t._type_
            if target is real:
                b = real_buffer(float("nan"))
                yield Arg(b, finite_in=False, output=None)
                for huge in (1e150, 1e30):  # finite, far out: an error or finite outputs
                    b = real_buffer(huge)
                    yield Arg(b, finite_in=finite(real(huge).value), in_range=False,
                              output=None if "const" in decl else b)
            elif isinstance(target, type) and issubclass(target, ctypes.Structure) and base.valid:
                z = (target * STRUCTS)()
                keep.append(z)
                yield Arg(z, valid=False, output=None if "const" in decl else z[0], may_crash=not status_fn)
            if (isinstance(target, type) and issubclass(target, ctypes.Structure) and status_fn
                    and "const" in decl and (target.__name__[:-2] + "_check") not in wm.functions):
                # an input struct without a check of its own (sensors, a state): each real field
                # NaN in turn (the parameter structs are test_fields.py's)
                reals_at = [off for _, off, lt in test_fields.leaves(target) if lt is real]
                if len(reals_at) <= 64:
                    for off in reals_at:
                        z = (target * STRUCTS)(*[base.value[0]] * STRUCTS) if base.valid else (target * STRUCTS)()
                        real.from_address(ctypes.addressof(z) + off).value = float("nan")
                        keep.append(z)
                        yield Arg(z, finite_in=False, valid=base.valid)

    names = sorted(n for n in wm.functions if not n.startswith("wm_ffi_") and n in decls)
    if len(sys.argv) > 3:
        names = [n for n in names if n in sys.argv[3].split(",")]
    calls = 0
    global passed, failed

    def run_one(name):
        global passed, failed
        calls = 0
        fn = wm.functions[name]
        ret_decl, param_decls = decls[name]
        types = list(fn.argtypes or [])
        status_fn = ret_decl == "wm_status"
        value_fn = fn.restype is real or (isinstance(fn.restype, type) and issubclass(fn.restype, ctypes.Structure))
        bases = [base_arg(t, d) for t, d in zip(types, param_decls)]
        plans = [list(bases)]
        for i, (t, d) in enumerate(zip(types, param_decls)):
            for v in variants(t, d, bases[i], status_fn):
                plan = list(bases)
                plan[i] = v
                plans.append(plan)
        for k, plan in enumerate(plans):
            fresh = [base_arg(t, d) if a in bases else a for a, t, d in zip(plan, types, param_decls)]
            desc = ("%s: call %d (0: every argument valid; then each argument's variants in turn: %s)"
                    % (name, k, ", ".join(
                                "%s %s" % (d, "=" if a in bases else "<- %r" % (
                                    a.value.value if isinstance(a.value, (ctypes.c_double, ctypes.c_float,
                                                                          ctypes.c_int32, ctypes.c_int64))
                                    else "NULL" if a.value is None else type(a.value).__name__))
                                for a, d in zip(plan, param_decls))))
            if last:
                with open(last, "w") as f:
                    f.write(desc + "\n")
            if any(a.may_crash for a in fresh):  # alone in a child: whatever it does is allowed
                pid = os.fork()
                if pid == 0:
                    null = os.open(os.devnull, os.O_WRONLY)  # a sanitizer's report of an allowed crash
                    os.dup2(null, 2)
                    fn(*[a.value for a in fresh])
                    sys.stdout.flush()
                    LIBC.exit(0)  # C's exit: a coverage build's counters are written, no unwinding
                os.waitpid(pid, 0)
                calls += 1
                del keep[:]
                check(True, "")
                continue
            result = fn(*[a.value for a in fresh])
            calls += 1
            del keep[:]
            finite_in = all(a.finite_in for a in fresh)
            if status_fn and result == wm.WM_OK and finite_in:
                bad = None
                for a in fresh:
                    if isinstance(a.output, ctypes.Array):
                        for k in list(range(8)) + list(range(8, BUFFER, 1024)):
                            if not finite(a.output[k]):
                                bad = "buffer[%d] = %r" % (k, a.output[k])
                                break
                    elif a.output is not None:
                        for path, v in real_leaves(a.output):
                            if not finite(v):
                                bad = "%s%s = %r" % (type(a.output).__name__, path, v)
                                break
                    if bad:
                        break
                check(bad is None, "%s: WM_OK with %s from finite arguments; %s" % (name, bad, desc))
            elif value_fn and finite_in and all(a.valid and a.in_range for a in fresh):
                if fn.restype is real:
                    check(not math.isnan(result), "%s: NaN from finite arguments; %s" % (name, desc))
                else:
                    nan = [p for p, v in real_leaves(result) if math.isnan(v)]
                    check(not nan, "%s: NaN in %s from finite arguments; %s" % (name, ",".join(nan[:3]), desc))
            else:
                check(True, "")
        return calls

    crashed = []
    for name in names:
        # each function in a child process: a crash is a finding with its name, not the end
        rd, wr = os.pipe()
        pid = os.fork()
        if pid == 0:
            os.close(rd)
            passed = failed = 0
            broken.clear()
            try:
                n = run_one(name)
                msg = "%d %d %d %s" % (n, passed, failed, ";".join("%s=%d" % kv for kv in broken.items()))
            except BaseException as e:  # noqa: B902 (reported, not raised, in the child)
                msg = "0 0 1 %s=1" % (name + ": " + repr(e)[:200]).replace(" ", "_").replace(";", ",")
            os.write(wr, msg.encode())
            os.close(wr)
            sys.stdout.flush()
            raise SystemExit(0)  # a normal exit: a coverage build's counters are written
        os.close(wr)
        data = b""
        while True:
            chunk = os.read(rd, 65536)
            if not chunk:
                break
            data += chunk
        os.close(rd)
        _, status = os.waitpid(pid, 0)
        if status != 0 or not data:
            crashed.append(name)
            check(False, "%s: crashed (signal %d) in %s" % (name, status & 0x7F, open(last).read().strip() if last else "?"))
            continue
        fields = data.decode().split(" ", 3)
        calls += int(fields[0])
        passed += int(fields[1])
        failed += int(fields[2])
        for kv in (fields[3].split(";") if len(fields) > 3 and fields[3] else []):
            k, v = kv.rsplit("=", 1)
            broken[k] = broken.get(k, 0) + int(v)
    print("functions called: %d, calls: %d" % (len(names), calls))
    for k, v in sorted(broken.items()):
        print("broken: %s (%d cases)" % (k, v))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
