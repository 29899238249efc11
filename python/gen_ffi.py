"""Writes the C source of the self-describing shared object (make shared).

The shared object carries, beside every WM_API function, tables that describe the headers'
public types: each struct's size and alignment and each field's offset, size, element count
and declared type (numbers from the C compiler: sizeof, offsetof), each enum's size and
enumerators' values, each function's and callback type's return and parameter types, the
integer and real #define constants, the workspace-length macros (WM_RK4_WORK_LEN(n) as the
function wm_ffi_WM_RK4_WORK_LEN), the version and the real type. The Python package
(python/walkmech) builds its ctypes types from those tables and checks ctypes' layout of each
struct against the compiler's before any call, so a mismatch is an error at import, never
garbage in a call.

The parser reads the headers' own style (one `typedef struct name { ... } name;` per struct,
`typedef enum name { ... } name;`, prototypes starting with WM_API); names ending in `_` are
private and skipped. A declaration it cannot read stops the generation with its text.

Usage: python3 python/gen_ffi.py out.c $(cat headers.txt)
"""
import re
import sys

IDENT = r"[A-Za-z_]\w*"


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def public(name):
    return not name.endswith("_")


def normalise_type(t):
    """'const  wm_real*' -> 'const wm_real *'"""
    t = re.sub(r"\s*\*\s*", " * ", t.strip())
    t = re.sub(r"\s+", " ", t).strip()
    return t.replace("* *", "**")


def parameter_type(p):
    """The type of one parameter declaration, its name removed ('const wm_real *y' ->
    'const wm_real *'; 'wm_real y[2]' and 'wm_real s[2][7]' -> 'wm_real *')."""
    p = p.strip()
    if p in ("", "void"):
        return None
    m = re.match(r"^(.*?)(%s)\s*((?:\[[^\]]*\])*)$" % IDENT, p)
    if not m or not m.group(1).strip():
        raise SystemExit("gen_ffi: cannot read parameter %r" % p)
    t = m.group(1)
    if m.group(3):
        t += " *"
    return normalise_type(t)


def parameter_list(params):
    params = params.strip()
    if params in ("", "void"):
        return []
    return [parameter_type(p) for p in params.split(",")]


def struct_fields(name, body):
    fields = []
    for stmt in body.split(";"):
        stmt = " ".join(stmt.split())
        if not stmt:
            continue
        if re.search(r"\(\s*\*", stmt):  # a function pointer member: opaque to the FFI
            m = re.search(r"\(\s*\*\s*(%s)\s*\)" % IDENT, stmt)
            if not m:
                raise SystemExit("gen_ffi: cannot read member %r of %s" % (stmt, name))
            fields.append((m.group(1), "void *", 0))
            continue
        m = re.match(r"^((?:(?:const|unsigned|signed|struct)\s+)*%s)\s+(.*)$" % IDENT, stmt)
        if not m:
            raise SystemExit("gen_ffi: cannot read member %r of %s" % (stmt, name))
        base = m.group(1)
        for decl in m.group(2).split(","):
            d = re.match(r"^\s*(\**)\s*(%s)\s*((?:\[[^\]]+\])*)\s*$" % IDENT, decl)
            if not d:
                raise SystemExit("gen_ffi: cannot read declarator %r of %s" % (decl, name))
            t = normalise_type(base + " " + d.group(1))
            fields.append((d.group(2), t, d.group(3).count("[")))  # array dimensions
    return fields


def parse(paths):
    structs, enums, callbacks, functions, constants = [], [], [], [], []
    sizes = []  # workspace-length macros of one argument, e.g. WM_RK4_WORK_LEN(n)
    seen = set()
    for path in paths:
        text = strip_comments(open(path).read())
        for m in re.finditer(r"typedef\s+struct\s+(%s)\s*\{([^{}]*)\}\s*(%s)\s*;" % (IDENT, IDENT),
                             text):
            if m.group(1) != m.group(3):
                raise SystemExit("gen_ffi: struct tag %s differs from its name %s"
                                 % (m.group(1), m.group(3)))
            if public(m.group(3)):
                structs.append((m.group(3), struct_fields(m.group(3), m.group(2))))
        for m in re.finditer(r"typedef\s+enum\s+(%s)\s*\{([^{}]*)\}\s*(%s)\s*;" % (IDENT, IDENT),
                             text):
            names = [e.split("=")[0].strip() for e in m.group(2).split(",") if e.strip()]
            enums.append((m.group(3), names))
        for m in re.finditer(r"typedef\s+([^;(){}]+?)\s*\(\s*\*\s*(%s)\s*\)\s*\(([^;{}]*)\)\s*;"
                             % IDENT, text):
            callbacks.append((m.group(2), normalise_type(m.group(1)), parameter_list(m.group(3))))
        for m in re.finditer(r"\bWM_API\s+([^;{}()]+?)\s*\b(wm_\w+)\s*\(([^;{}()]*)\)\s*;", text):
            if public(m.group(2)) and m.group(2) not in seen:
                seen.add(m.group(2))
                functions.append((m.group(2), normalise_type(m.group(1)),
                                  parameter_list(m.group(3))))
        for m in re.finditer(r"^[ \t]*#[ \t]*define[ \t]+(WM_\w+)[ \t]+([^\n]+)$", text, re.M):
            value = m.group(2).strip()
            numeric = re.match(r"^[-+0-9.eExXuUlLfF() ]+$", value.replace("WM_R(", "("))
            if numeric and public(m.group(1)) and m.group(1) not in constants:
                constants.append(m.group(1))
        for m in re.finditer(r"^[ \t]*#[ \t]*define[ \t]+(WM_\w+_LEN)\((%s)\)" % IDENT, text, re.M):
            sizes.append(m.group(1))
    return structs, enums, callbacks, functions, constants, sizes


def docs(paths):
    """Each function's documentation: the comment that ends right before its first prototype
    (the header's own words, whitespace folded), or the comment a group of prototypes shares."""
    found = {}
    for path in paths:
        text = open(path).read()
        for m in re.finditer(r"/\*((?:(?!\*/).)*)\*/((?:\s*WM_API\s+[^;{}()]+?\s*\bwm_\w+\s*\([^;{}()]*\)\s*;)+)",
                             text, re.S):
            doc = " ".join(m.group(1).split())
            for fm in re.finditer(r"\b(wm_\w+)\s*\(", m.group(2)):
                if public(fm.group(1)) and fm.group(1) not in found:
                    found[fm.group(1)] = doc
    return found


def c_string(s):
    return '"%s"' % s.replace("\\", "\\\\").replace('"', '\\"')


def write(out, headers):
    structs, enums, callbacks, functions, constants, sizes = parse(headers)
    for macro in sizes:  # as functions, so that a caller need not rewrite the formula
        functions.append(("wm_ffi_" + macro, "size_t", ["size_t"]))
    o = []
    o.append("/* Generated by python/gen_ffi.py from %s: do not edit. */" % " ".join(headers))
    o.append('#define WM_API __attribute__((visibility("default")))')
    for h in headers:
        o.append('#include "%s"' % h)
    o.append("#include <stddef.h>")
    o.append('#define WM_FFI_EXPORT __attribute__((visibility("default")))')
    o.append("""
typedef struct wm_ffi_struct { const char *name; unsigned long size, align; } wm_ffi_struct;
typedef struct wm_ffi_field {
    const char *owner, *name, *type; /* the declared type, e.g. "const wm_knee_t *" */
    unsigned long offset, size, count; /* count: elements of an array member (all its
                                          dimensions), 0 if not one */
} wm_ffi_field;
typedef struct wm_ffi_enum { const char *name; unsigned long size; } wm_ffi_enum;
typedef struct wm_ffi_constant { const char *name; double value; } wm_ffi_constant;
typedef struct wm_ffi_function {
    const char *name, *ret, *params; /* params: the types, comma-separated, "" for none */
} wm_ffi_function;""")
    for macro in sizes:
        o.append("WM_FFI_EXPORT size_t wm_ffi_%s(size_t n);" % macro)
        o.append("WM_FFI_EXPORT size_t wm_ffi_%s(size_t n) { return %s(n); }" % (macro, macro))
    for i, (name, _) in enumerate(structs):
        o.append("struct wm_ffi_align_%d { char c; %s t; };" % (i, name))
    o.append("WM_FFI_EXPORT const wm_ffi_struct wm_ffi_structs[] = {")
    for i, (name, _) in enumerate(structs):
        o.append("    {%s, sizeof(%s), offsetof(struct wm_ffi_align_%d, t)}," % (c_string(name), name, i))
    o.append("};")
    o.append("WM_FFI_EXPORT const wm_ffi_field wm_ffi_fields[] = {")
    n_fields = 0
    for name, fields in structs:
        for fname, ftype, dims in fields:
            member = "((%s *)0)->%s" % (name, fname)
            # an array's element count (all dimensions: ctypes lays it out flat, as C does)
            count = "sizeof(%s) / sizeof(%s%s)" % (member, member, "[0]" * dims) if dims else "0"
            o.append("    {%s, %s, %s, offsetof(%s, %s), sizeof(%s), %s},"
                     % (c_string(name), c_string(fname), c_string(ftype), name, fname, member, count))
            n_fields += 1
    o.append("};")
    o.append("WM_FFI_EXPORT const wm_ffi_enum wm_ffi_enums[] = {")
    for name, _ in enums:
        o.append("    {%s, sizeof(%s)}," % (c_string(name), name))
    o.append("};")
    o.append("WM_FFI_EXPORT const wm_ffi_constant wm_ffi_constants[] = {")
    n_constants = 0
    for _, names in enums:
        for e in names:
            o.append("    {%s, (double)%s}," % (c_string(e), e))
            n_constants += 1
    for c in constants:
        o.append("#ifdef %s\n    {%s, (double)(%s)},\n#endif" % (c, c_string(c), c))
    o.append("    {0, 0.0}\n};")
    for table, rows in (("wm_ffi_functions", functions), ("wm_ffi_callbacks", callbacks)):
        o.append("WM_FFI_EXPORT const wm_ffi_function %s[] = {" % table)
        for name, ret, params in rows:
            o.append("    {%s, %s, %s}," % (c_string(name), c_string(ret), c_string(",".join(params))))
        o.append("};")
    notes = docs(headers)  # a table of its own: the five rows the package checks stay as they are
    o.append("WM_FFI_EXPORT const char *const wm_ffi_docs[] = {")
    for name, _, _ in functions:
        if name in notes:
            o.append("    %s, %s," % (c_string(name), c_string(notes[name])))
    o.append("    0, 0};")
    o.append("""WM_FFI_EXPORT const unsigned long wm_ffi_counts[] = {
    sizeof(wm_ffi_structs) / sizeof(wm_ffi_structs[0]),
    sizeof(wm_ffi_fields) / sizeof(wm_ffi_fields[0]),
    sizeof(wm_ffi_enums) / sizeof(wm_ffi_enums[0]),
    sizeof(wm_ffi_constants) / sizeof(wm_ffi_constants[0]) - 1,
    sizeof(wm_ffi_functions) / sizeof(wm_ffi_functions[0]),
    sizeof(wm_ffi_callbacks) / sizeof(wm_ffi_callbacks[0])};
/* the tables' own row sizes, so a reader can check its declarations of them */
WM_FFI_EXPORT const unsigned long wm_ffi_row_sizes[] = {sizeof(wm_ffi_struct), sizeof(wm_ffi_field),
    sizeof(wm_ffi_enum), sizeof(wm_ffi_constant), sizeof(wm_ffi_function)};
WM_FFI_EXPORT const char wm_ffi_version[] = WM_VERSION_STRING;
WM_FFI_EXPORT const char wm_ffi_real[] =
#ifdef WM_FLOAT
    "float";
#else
    "double";
#endif
WM_FFI_EXPORT const unsigned long wm_ffi_real_size = sizeof(wm_real);""")
    with open(out, "w") as f:
        f.write("\n".join(o) + "\n")
    return len(structs), n_fields, len(functions)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    write(sys.argv[1], sys.argv[2:])
