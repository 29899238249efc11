#!/bin/sh
# Branch (and line) coverage of each header by the test programs (and by the Python attack on
# every struct's check, through a shared object built the same way): gcc --coverage at -O0,
# the double build, then gcov -b. A branch counts as taken when any test program took it (the
# union over programs, keyed by header line and branch number). Prints a line per header and
# the closing `branch_coverage_pct = X` over all headers. Used by `make coverage`.
set -eu
GCC=${GCC:-gcc}
HEADERS=${HEADERS:-$(cat headers.txt)}
dir=build/coverage
rm -rf "$dir" && mkdir -p "$dir"
ln -s ../../data "$dir/data" # the tests read the shipped data (and tests/data) by relative paths
ln -s ../../tests "$dir/tests"
for src in tests/test_*.c; do
    t=$(basename "$src" .c)
    (cd "$dir" && $GCC -std=c99 -O0 --coverage -Wall -Wextra -Werror "../../$src" -o "$t" -lm &&
        ./"$t" >"$t.log") || { echo "coverage: $t failed"; exit 1; }
    (cd "$dir" && gcov -b -c -l -o . "$t" >/dev/null 2>&1)
done
# the Python tests that attack every public struct (tests/python/test_fields.py) through a
# shared object built with coverage: their branches count like a test program's
py=python3
for p in python3 /usr/bin/python3; do
    if command -v $p >/dev/null 2>&1 && $p -c 'import ctypes' 2>/dev/null; then py=$p; break; fi
done
${MAKE:-make} -s build/walkmech_ffi.c >/dev/null
# (their verdicts are make python-test's; here they only count what they reach)
(cd "$dir" && $GCC -std=c99 -O0 --coverage -fPIC -shared -fvisibility=hidden -I../.. ../walkmech_ffi.c \
    -o pyfields -lm && { $py ../../tests/python/test_fields.py ./pyfields >pyfields.log 2>&1;
    $py ../../tests/python/test_calls.py ./pyfields >pycalls.log 2>&1; true; } &&
    gcov -b -c -l pyfields-walkmech_ffi.gcda >/dev/null 2>&1) || { echo "coverage: the Python attack's library failed to build"; exit 1; }
cd "$dir"
for h in $HEADERS; do
    cat ./*"##$h.gcov" 2>/dev/null | awk -v h="$h" '
        /^ *(-|#####|=====|[0-9]+\*?):/ {
            split($0, f, ":"); ln = f[2] + 0; c = f[1]; gsub(/[ *]/, "", c);
            if (c != "-" && ln > 0) { lines[ln] = 1; if (c != "#####" && c != "=====") lhit[ln] = 1 }
            bi = 0; next }
        /^branch/ { key = ln ":" bi++; br[key] = 1; if ($3 == "taken" && $4 + 0 > 0) bhit[key] = 1 }
        END {
            for (k in br) bt++; for (k in bhit) bv++; for (k in lines) lt++; for (k in lhit) lv++;
            printf "%-14s branches %5d / %5d  %6.2f %%   lines %5d / %5d  %6.2f %%\n", h, bv, bt,
                   bt ? 100 * bv / bt : 100, lv, lt, lt ? 100 * lv / lt : 100;
            printf "TOTAL %d %d\n", bv, bt > "/dev/stderr" }' 2>>totals.txt
done
# every untaken branch, a line each (header, line, how many of its branches, the source) in
# uncovered.txt: docs/coverage.md gives the reason of each
for h in $HEADERS; do
    cat ./*"##$h.gcov" 2>/dev/null | awk -v h="$h" '
        /^ *(-|#####|=====|[0-9]+\*?):/ {
            split($0, f, ":"); ln = f[2] + 0; t = $0; sub(/^[^:]*:[^:]*:/, "", t); src[ln] = t;
            bi = 0; next }
        /^branch/ { key = ln ":" bi++; br[key] = 1; if ($3 == "taken" && $4 + 0 > 0) bhit[key] = 1 }
        END { for (k in br) if (!(k in bhit)) { split(k, a, ":"); miss[a[1]]++ }
              for (l in miss) printf "%s:%d %d %s\n", h, l, miss[l], src[l] }' | sort -t: -k2 -n
done >uncovered.txt
awk '{v += $2; t += $3} END {printf "branch_coverage_pct = %.2f %%\n", t ? 100 * v / t : 100}' totals.txt
echo "untaken branches: $dir/uncovered.txt"
