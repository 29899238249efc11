"""walkmech from Python: the C library's shared object through the standard library's ctypes.

    import walkmech
    wm = walkmech.load()                  # build/libwalkmech.so (double); real="float" for
                                          # build/libwalkmech_float.so
    f = wm.wm_damper_linear(30.0, -0.5)   # a wm_force struct: f.f, f.df_dx, f.df_dv
    knee = wm.wm_knee_default(wm.WM_KNEE_ATK)
    wm.check(wm.wm_knee_check(knee))      # raises walkmech.Error on a status other than WM_OK

Every WM_API function of the headers (headers.txt) is an attribute of the loaded library, with its
argument and return types set; every public struct is a ctypes.Structure class of the same
name (wm.wm_knee_t), every enumerator and numeric #define a number (wm.WM_OK, wm.WM_MB_MAX_BODIES),
every callback type a ctypes.CFUNCTYPE (wm.wm_rhs_fn), every workspace-length macro a
function (wm.WM_RK4_WORK_LEN(2) == 16). A member array of several dimensions is one flat
array in row-major order, as C lays it out (wm_biped_contact_state.anchor[2][5]: index
5 leg + point). Pointers to structs take the struct
itself (ctypes passes it by reference); arrays of reals are made by wm.reals(n or values) or
taken from numpy by wm.pointer(array) (checks the dtype against the library's real type).

Nothing is declared twice: the shared object describes itself (python/gen_ffi.py writes its
tables from the headers; the C compiler fills in sizes and offsets), the types here are built
from that description, and at load every struct's size, alignment and field offsets as ctypes
lays them out are compared with the compiler's. A difference raises LayoutError and nothing is
called. The library's version and real type are wm.version and wm.real.

The library is found at load(path), else $WALKMECH_LIBRARY, else next to this package, else in
the repository's build/ folder (make shared builds both precisions there).
"""
import ctypes
import os

__all__ = ["load", "Library", "Error", "LayoutError"]


class Error(RuntimeError):
    """A walkmech status other than WM_OK; .status holds it."""

    def __init__(self, status, text):
        RuntimeError.__init__(self, "walkmech status %d: %s" % (status, text))
        self.status = status


class LayoutError(ImportError):
    """ctypes' layout of a struct differs from the C compiler's (or a table is unreadable)."""


class _StructRow(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("size", ctypes.c_ulong), ("align", ctypes.c_ulong)]


class _FieldRow(ctypes.Structure):
    _fields_ = [("owner", ctypes.c_char_p), ("name", ctypes.c_char_p), ("type", ctypes.c_char_p),
                ("offset", ctypes.c_ulong), ("size", ctypes.c_ulong), ("count", ctypes.c_ulong)]


class _EnumRow(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("size", ctypes.c_ulong)]


class _ConstantRow(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("value", ctypes.c_double)]


class _FunctionRow(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("ret", ctypes.c_char_p), ("params", ctypes.c_char_p)]


_ROWS = (_StructRow, _FieldRow, _EnumRow, _ConstantRow, _FunctionRow)
_INTEGERS = {1: ctypes.c_int8, 2: ctypes.c_int16, 4: ctypes.c_int32, 8: ctypes.c_int64}
_PRIMITIVES = {"double": ctypes.c_double, "float": ctypes.c_float, "int": ctypes.c_int,
               "unsigned": ctypes.c_uint, "unsigned int": ctypes.c_uint, "long": ctypes.c_long,
               "unsigned long": ctypes.c_ulong, "size_t": ctypes.c_size_t, "char": ctypes.c_char,
               "unsigned char": ctypes.c_ubyte}


def _candidates(real):
    name = "libwalkmech.so" if real == "double" else "libwalkmech_float.so"
    here = os.path.dirname(os.path.abspath(__file__))
    env = os.environ.get("WALKMECH_LIBRARY")
    if env:
        yield env
    yield os.path.join(here, name)
    yield os.path.join(here, "..", "..", "build", name)


def _table(dll, name, row, count):
    return (row * count).in_dll(dll, name) if count else []


class Library(object):
    """One loaded shared object; see the module's documentation."""

    def __init__(self, path):
        self._dll = ctypes.CDLL(path)
        self.path = path
        try:
            row_sizes = (ctypes.c_ulong * len(_ROWS)).in_dll(self._dll, "wm_ffi_row_sizes")
            counts = (ctypes.c_ulong * 6).in_dll(self._dll, "wm_ffi_counts")
        except ValueError:
            raise LayoutError("%s has no walkmech tables (build it with make shared)" % path)
        for row, size in zip(_ROWS, row_sizes):
            if ctypes.sizeof(row) != size:
                raise LayoutError("%s: table row %s is %d bytes in C, %d here"
                                  % (path, row.__name__, size, ctypes.sizeof(row)))
        self.version = (ctypes.c_char * 32).in_dll(self._dll, "wm_ffi_version").value.decode()
        self.real = (ctypes.c_char * 8).in_dll(self._dll, "wm_ffi_real").value.decode()
        self.real_size = ctypes.c_ulong.in_dll(self._dll, "wm_ffi_real_size").value
        self.real_type = {"double": ctypes.c_double, "float": ctypes.c_float}[self.real]
        if ctypes.sizeof(self.real_type) != self.real_size:
            raise LayoutError("wm_real is %d bytes in C, %s is %d"
                              % (self.real_size, self.real, ctypes.sizeof(self.real_type)))
        n_structs, n_fields, n_enums, n_constants, n_functions, n_callbacks = counts
        self._enum_sizes = {r.name.decode(): r.size
                            for r in _table(self._dll, "wm_ffi_enums", _EnumRow, n_enums)}
        self.constants = {}
        for r in _table(self._dll, "wm_ffi_constants", _ConstantRow, n_constants):
            v = r.value
            self.constants[r.name.decode()] = int(v) if v == int(v) and abs(v) < 2 ** 62 else v
        self.types = {}
        self._build_structs(_table(self._dll, "wm_ffi_structs", _StructRow, n_structs),
                            _table(self._dll, "wm_ffi_fields", _FieldRow, n_fields),
                            _table(self._dll, "wm_ffi_callbacks", _FunctionRow, n_callbacks))
        self.functions = {}
        notes = self._docs()
        for r in _table(self._dll, "wm_ffi_functions", _FunctionRow, n_functions):
            name = r.name.decode()
            fn = getattr(self._dll, name)
            fn.restype = self._ctype(r.ret.decode(), where=name)
            fn.argtypes = [self._ctype(p, where=name) for p in _split(r.params)]
            if fn.restype is ctypes.c_char_p:  # text comes back as str, not bytes
                fn.errcheck = _text
            # help(wm.wm_knee_torque): its prototype and the header's comment above it
            fn.__doc__ = "%s %s(%s)\n\n%s" % (r.ret.decode(), name, ", ".join(_split(r.params)),
                                              notes.get(name, ""))
            self.functions[name] = fn
            if name.startswith("wm_ffi_"):  # a workspace macro: wm.WM_RK4_WORK_LEN(n)
                self.functions[name[len("wm_ffi_"):]] = fn

    def _docs(self):
        """name -> the header's comment on it (wm_ffi_docs: name, text pairs, NULL-ended)."""
        notes, i = {}, 0
        try:
            table = ctypes.POINTER(ctypes.c_char_p).in_dll(self._dll, "wm_ffi_docs")
        except ValueError:
            return notes
        arr = ctypes.cast(ctypes.addressof(table), ctypes.POINTER(ctypes.c_char_p))
        while arr[i] is not None:
            notes[arr[i].decode()] = arr[i + 1].decode()
            i += 2
        return notes

    # -- types ---------------------------------------------------------------------------------
    def _ctype(self, decl, where):
        """The ctypes type of a declared type such as 'const wm_real *' or 'wm_rhs_fn'."""
        words = decl.replace("*", " * ").split()
        stars = words.count("*")
        base = " ".join(w for w in words if w not in ("*", "const"))
        if base == "void":
            return None if stars == 0 else ctypes.c_void_p if stars == 1 else ctypes.POINTER(ctypes.c_void_p)
        if base == "char" and stars == 1:
            return ctypes.c_char_p
        if base == "wm_real":
            t = self.real_type
        elif base in self._enum_sizes:
            t = _INTEGERS[self._enum_sizes[base]]
        elif base in _PRIMITIVES:
            t = _PRIMITIVES[base]
        elif base in self.types:
            t = self.types[base]
        else:
            raise LayoutError("%s: unknown type %r" % (where, decl))
        for _ in range(stars):
            t = ctypes.POINTER(t)
        return t

    def _build_structs(self, struct_rows, field_rows, callback_rows):
        structs = [(r.name.decode(), r.size, r.align) for r in struct_rows]
        fields = {}
        for r in field_rows:
            fields.setdefault(r.owner.decode(), []).append(
                (r.name.decode(), r.type.decode(), r.offset, r.size, r.count))
        callbacks = {r.name.decode(): (r.ret.decode(), _split(r.params)) for r in callback_rows}
        for name, _, _ in structs:  # declared first: pointers may point forward
            # no __dict__: a misspelt field is an AttributeError, not a silent new attribute
            self.types[name] = type(name, (ctypes.Structure,),
                                    {"__repr__": _struct_repr, "__slots__": ()})

        def by_value(decls):  # what must be complete first: structs and callbacks, not pointers
            return [_base(t) for t in decls if "*" not in t and
                    (_base(t) in callbacks or _base(t) in fields or _base(t) in self.types)]

        done, busy = set(), set()

        def build(name):
            if name in done:
                return
            if name in busy:
                raise LayoutError("types that contain each other: %s" % name)
            busy.add(name)
            if name in callbacks:
                ret, params = callbacks[name]
                for dep in by_value([ret] + params):
                    build(dep)
                self.types[name] = _nullable(name, ctypes.CFUNCTYPE(
                    self._ctype(ret, where=name), *[self._ctype(p, where=name) for p in params]))
            else:
                members = fields.get(name, [])
                for dep in by_value([m[1] for m in members]):
                    build(dep)
                self.types[name]._fields_ = [
                    (f, self._ctype(t, where=name + "." + f) * n if n else
                     self._ctype(t, where=name + "." + f)) for f, t, _, _, n in members]
            busy.discard(name)
            done.add(name)

        for name in list(callbacks) + [s[0] for s in structs]:
            build(name)
        problems = []
        for name, size, align in structs:
            cls = self.types[name]
            if ctypes.sizeof(cls) != size or ctypes.alignment(cls) != align:
                problems.append("%s: %d bytes aligned to %d in C, %d aligned to %d in ctypes"
                                % (name, size, align, ctypes.sizeof(cls), ctypes.alignment(cls)))
            for fname, _, offset, fsize, _ in fields.get(name, []):
                member = getattr(cls, fname)
                if member.offset != offset or member.size != fsize:
                    problems.append("%s.%s: offset %d size %d in C, offset %d size %d in ctypes"
                                    % (name, fname, offset, fsize, member.offset, member.size))
        if problems:
            raise LayoutError("struct layouts differ:\n  " + "\n  ".join(problems))

    # -- conveniences --------------------------------------------------------------------------
    def __getattr__(self, name):
        for table in ("functions", "types", "constants"):
            d = self.__dict__.get(table)
            if d is not None and name in d:
                return d[name]
        raise AttributeError("walkmech has no %r" % name)

    def check(self, status, params=None):
        """Raises Error unless status is WM_OK; returns it. With params, the parameter struct
        that status is the check of (wm.check(wm.wm_knee_check(k), k)), the message names the
        field that fails: a non-finite one, else the first whose default value
        (<name>_default(), where one takes no argument) makes the check pass."""
        if status != self.constants["WM_OK"]:
            text = self.functions["wm_status_str"](status)
            if params is not None:
                field = self.failing_field(params)
                if field:
                    text += " (%s)" % field
            raise Error(status, text)
        return status

    def failing_field(self, params):
        """The field of a parameter struct that its check (<name>_check, the struct's type
        named wm_<name>_t or wm_<name>) refuses, as 'wm_knee_t.spring.k = nan'; None when no
        single field can be named."""
        tname = type(params).__name__
        base = tname[:-2] if tname.endswith("_t") else tname
        check = self.functions.get(base + "_check")
        if check is None:
            return None
        for path, value in _leaves(params, tname):
            if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
                return "%s = %r" % (path, value)
        default = self.functions.get(base + "_default")
        if default is None or default.argtypes:
            return None
        good = default()
        if check(good) != self.constants["WM_OK"]:
            return None
        for name, _ in type(params)._fields_:  # the first field whose default repairs the check
            trial = type(params).from_buffer_copy(params)
            setattr(trial, name, getattr(good, name))
            if check(trial) == self.constants["WM_OK"]:
                value = getattr(params, name)
                shown = list(value) if isinstance(value, ctypes.Array) else value
                return "%s.%s = %r (default %r)" % (tname, name, shown, _shown(getattr(good, name)))
        return None

    def reals(self, n_or_values):
        """A ctypes array of wm_real: n zeros, or a copy of a sequence."""
        if isinstance(n_or_values, int):
            return (self.real_type * n_or_values)()
        values = list(n_or_values)
        return (self.real_type * len(values))(*values)

    def pointer(self, array):
        """A wm_real pointer into a numpy array (C-contiguous, of the library's real dtype)."""
        dtype = {"double": "float64", "float": "float32"}[self.real]
        if str(array.dtype) != dtype or not array.flags["C_CONTIGUOUS"]:
            raise TypeError("need a C-contiguous %s array, got %s" % (dtype, array.dtype))
        return array.ctypes.data_as(ctypes.POINTER(self.real_type))

    def function_pointer(self, name):
        """A C function of the library as a value of its callback type (e.g. the swing leg's
        right-hand side for wm_rk4_make), so a loop stays in C: function_pointer(
        'wm_swing_leg_rhs') is a wm_rhs_fn."""
        fn = self.functions[name]
        for cb, t in self.types.items():
            if hasattr(t, "_argtypes_") and list(t._argtypes_) == list(fn.argtypes) \
                    and t._restype_ == fn.restype:
                return ctypes.cast(fn, t)
        raise TypeError("%s matches no callback type" % name)


def _nullable(name, prototype):
    """A callback type whose parameters also take None (a NULL function pointer)."""
    def from_param(cls, obj):
        return cls() if obj is None else prototype.from_param(obj)
    return type(name, (prototype,), {"from_param": classmethod(from_param),
                                     "_flags_": prototype._flags_,
                                     "_argtypes_": prototype._argtypes_,
                                     "_restype_": prototype._restype_})


def _text(result, func, args):
    return result.decode() if result is not None else None


def _shown(v):
    return list(v) if isinstance(v, ctypes.Array) else v


def _leaves(obj, path):
    """(path, value) of every scalar inside a struct or array, depth first."""
    if isinstance(obj, ctypes.Structure):
        for name, _ in obj._fields_:
            for leaf in _leaves(getattr(obj, name), path + "." + name):
                yield leaf
    elif isinstance(obj, ctypes.Array):
        for i, v in enumerate(obj):
            for leaf in _leaves(v, "%s[%d]" % (path, i)):
                yield leaf
    else:
        yield path, obj


def _split(params):
    text = params.decode() if isinstance(params, bytes) else params
    return [p for p in text.split(",") if p]


def _base(decl):
    return " ".join(w for w in decl.replace("*", " ").split() if w != "const")


def _struct_repr(self):
    def show(v):
        return repr(list(v)) if isinstance(v, ctypes.Array) else repr(v)
    return "%s(%s)" % (type(self).__name__,
                       ", ".join("%s=%s" % (f[0], show(getattr(self, f[0]))) for f in self._fields_))


_loaded = {}


def load(path=None, real="double"):
    """The library (loaded once per path): real is "double" or "float"."""
    if real not in ("double", "float"):
        raise ValueError("real is 'double' or 'float'")
    env = os.environ.get("WALKMECH_LIBRARY")
    if path is None and env and not os.path.exists(env):  # a named library is no fallback
        raise OSError("$WALKMECH_LIBRARY names %s, which does not exist" % env)
    paths = [path] if path else list(_candidates(real))
    for p in paths:
        if p and os.path.exists(p):
            p = os.path.abspath(p)
            if p not in _loaded:
                lib = Library(p)
                if path is None and lib.real != real:
                    raise LayoutError("%s holds wm_real = %s, not %s" % (p, lib.real, real))
                _loaded[p] = lib
            return _loaded[p]
    raise OSError("libwalkmech not found (tried %s); run make shared" % ", ".join(paths))
