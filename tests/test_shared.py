"""Smoke test of the shared-object build (make shared) through Python's ctypes: the library's
functions are callable from another language, structs by value included. Expected values are
hand calculations, as in tests/test_walkmech.c. Ends with "N passed, M failed"."""
import ctypes
import math
import sys

lib = ctypes.CDLL(sys.argv[1] if len(sys.argv) > 1 else "build/libwalkmech.so")
passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAIL", what)


class Force(ctypes.Structure):
    _fields_ = [("f", ctypes.c_double), ("df_dx", ctypes.c_double), ("df_dv", ctypes.c_double)]


class HuntCrossley(ctypes.Structure):
    _fields_ = [("k", ctypes.c_double), ("n", ctypes.c_double), ("lam", ctypes.c_double)]


lib.wm_damper_linear.restype = Force
lib.wm_damper_linear.argtypes = [ctypes.c_double, ctypes.c_double]
r = lib.wm_damper_linear(30.0, -0.5)  # 30 N s/m at -0.5 m/s: -15 N, slope 30
check(abs(r.f + 15.0) < 1e-12 and r.df_dv == 30.0, "wm_damper_linear")

lib.wm_contact_hunt_crossley.restype = Force
lib.wm_contact_hunt_crossley.argtypes = [ctypes.POINTER(HuntCrossley), ctypes.c_double, ctypes.c_double]
hc = HuntCrossley(1e5, 1.5, 0.5)
r = lib.wm_contact_hunt_crossley(ctypes.byref(hc), 0.004, 0.2)  # d^1.5 (k + lambda d')
check(abs(r.f - 0.004 ** 1.5 * 100000.1) < 1e-6, "wm_contact_hunt_crossley")

lib.wm_status_str.restype = ctypes.c_char_p
lib.wm_status_str.argtypes = [ctypes.c_int]
check(lib.wm_status_str(0) == b"ok", "wm_status_str")

class Shape(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in
                ("w", "c", "N", "K", "eps_ref", "tau_act", "tau_deact", "s_min", "a_min")]


lib.wm_muscle_shape_default.restype = Shape  # a struct returned by value
shape = lib.wm_muscle_shape_default()
check(shape.w == 0.56 and abs(shape.c - math.log(0.05)) < 1e-12, "wm_muscle_shape_default")
lib.wm_muscle_fl.restype = ctypes.c_double
lib.wm_muscle_fl.argtypes = [ctypes.POINTER(Shape), ctypes.c_double, ctypes.c_void_p]
check(abs(lib.wm_muscle_fl(ctypes.byref(shape), 1.56, None) - 0.05) < 1e-12, "wm_muscle_fl(1 + w)")

print("%d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
