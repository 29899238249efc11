#!/bin/sh
# make python-test: the Python package (python/walkmech) over both shared objects against the
# same computations compiled in C (tests/python/test_python.py), a packed-struct build that it
# must refuse, the README's Python example, the worked example, and the CMA-ES tooling (a
# process pool, MPI over two ranks; the biped experiment and the reflex walker's optimisation,
# --quick) (examples/python/knee_sweep.py --quick) with its figure
# checked for curves. Runs under a python3 that has numpy and matplotlib when there is one
# (Debian's python3-numpy and python3-matplotlib live in /usr/bin/python3, which a pyenv
# python3 earlier in PATH does not see). Ends with "N passed, M failed".
set -u
b=build
pass=0
fail=0
# adds a test program's closing "N passed, M failed" ($1: its log; $2: its exit status, a
# non-zero one without a failure counted as one)
add_summary() {
    cat "$1"
    line=$(tail -n 1 "$1")
    case "$line" in
        *" passed, "*" failed") p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
            pass=$((pass + p)); fail=$((fail + f)); [ "$2" = 0 ] || [ "$f" != 0 ] || fail=$((fail + 1)) ;;
        *) fail=$((fail + 1)) ;;
    esac
}
res() { if [ "$2" = 0 ]; then pass=$((pass + 1)); echo "python $1: ok"; else fail=$((fail + 1)); echo "python $1: FAILED"; fi; }
py=python3
for p in python3 /usr/bin/python3; do
    if command -v $p >/dev/null 2>&1 && $p -c 'import numpy, matplotlib' 2>/dev/null; then py=$p; break; fi
done
CC=${GCC:-gcc}
if ! ${MAKE:-make} -s shared >$b/python.build.log 2>&1 ||
    ! $CC -std=c99 -O2 -fpack-struct=1 -fPIC -shared -fvisibility=hidden -I. $b/walkmech_ffi.c \
        -o $b/libwalkmech_packed.so -lm >>$b/python.build.log 2>&1 ||
    ! $CC -std=c99 -O2 -Wall -Wextra -Werror -I. tests/python/swing_ref.c -o $b/swing_ref -lm >>$b/python.build.log 2>&1 ||
    ! $CC -std=c99 -O2 -Wall -Wextra -Werror -DWM_FLOAT -I. tests/python/swing_ref.c -o $b/swing_ref_float -lm \
        >>$b/python.build.log 2>&1; then
    cat $b/python.build.log
    echo "0 passed, 1 failed"
    exit 1
fi
$py tests/python/test_python.py $b "$(./$b/swing_ref)" "$(./$b/swing_ref_float)" >$b/python-test.log 2>&1
add_summary $b/python-test.log $?
# the Python examples as programs (argparse): --help exits 0, an unknown option exits 2
st=0
for e in examples/python/*.py; do
    $py "$e" --help >/dev/null 2>&1 || st=1
    $py "$e" --no-such-option >/dev/null 2>&1; [ $? = 2 ] || st=1
done
res "the Python examples answer --help and refuse an unknown option (exit 2)" $st
# every parameter struct's check against NaN and +-Inf in every field, and every public
# function against hostile arguments (each in a child process: a crash is a finding with its
# name), both precisions; the double build once more under ASan and UBSan (gcc's runtimes
# preloaded into python3)
for so in libwalkmech.so libwalkmech_float.so; do
    $py tests/python/test_fields.py $b/$so >$b/python-fields-$so.log 2>&1
    add_summary $b/python-fields-$so.log $?
    timeout 900 $py tests/python/test_calls.py $b/$so $b/python-calls-$so.last >$b/python-calls-$so.log 2>&1
    add_summary $b/python-calls-$so.log $?
done
asan=$($CC -print-file-name=libasan.so) ubsan=$($CC -print-file-name=libubsan.so)
if [ -f "$asan" ] && [ -f "$ubsan" ] &&
    $CC -std=c99 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fPIC -shared \
        -fvisibility=hidden -I. $b/walkmech_ffi.c -o $b/libwalkmech_asan.so -lm >$b/python-asan.build.log 2>&1; then
    LD_PRELOAD="$asan:$ubsan" ASAN_OPTIONS=detect_leaks=0 timeout 1800 $py tests/python/test_calls.py \
        $b/libwalkmech_asan.so $b/python-calls-asan.last >$b/python-calls-asan.log 2>&1
    add_summary $b/python-calls-asan.log $?
else
    echo "SKIP python calls under ASan: gcc's libasan or libubsan not found"
fi
# pip install . in a virtual environment (Debian's python3-venv, python3-wheel; no network: the
# system's setuptools and wheel) gives a package that loads both precisions from anywhere
if $py -c 'import venv, wheel, setuptools' 2>/dev/null; then
    rm -rf $b/venv $b/pip-src && git ls-files -z | { mkdir -p $b/pip-src && xargs -0 cp --parents -t $b/pip-src; } &&
        $py -m venv --system-site-packages $b/venv >$b/pip.log 2>&1 &&
        (cd $b/pip-src && ../venv/bin/pip install --no-build-isolation --no-index . >>../pip.log 2>&1) &&
        (cd / && "$OLDPWD/$b/venv/bin/python" -c '
import walkmech
d, f = walkmech.load(), walkmech.load(real="float")
assert d.real == "double" and f.real == "float" and "site-packages" in d.path, d.path
assert d.wm_status_str(d.WM_OK) == "ok"
print("pip package:", d.path)' >>"$OLDPWD/$b/pip.log" 2>&1)
    st=$?
    [ $st = 0 ] || tail -n 20 $b/pip.log
    res "pip install . in a virtual environment loads both precisions" $st
else
    echo "SKIP python pip install: python3-venv or python3-wheel not installed"
fi
awk '/^```python$/{f=1; next} /^```$/{f=0} f' README.md >$b/readme.py
$py $b/readme.py >$b/readme.py.log 2>&1
res "the README's Python example" $?
if $py -c 'import numpy, matplotlib' 2>/dev/null; then
    mkdir -p $b/plots
    $py examples/python/knee_sweep.py $b/plots/knee_sweep.png --quick >$b/knee_sweep.log 2>&1
    st=$?
    tail -n 1 $b/knee_sweep.log | grep -q '^[a-z_0-9]* = ' && ! grep -qi 'nan\|inf ' $b/knee_sweep.log
    res "worked example (knee_sweep.py --quick)" $((st + $?))
    python3 tests/plots/check_png.py $b/plots/knee_sweep.png >$b/knee_sweep.png.log 2>&1
    res "worked example's figure has curves" $?
else
    echo "SKIP python worked example: python3-numpy or python3-matplotlib not installed"
fi
# the optimisation tooling (python3-cmaes), over a process pool and, with Open MPI and mpi4py,
# over two ranks on the loopback
if $py -c 'import cmaes, numpy' 2>/dev/null; then
    $py tests/python/test_optimize.py >$b/optimize.log 2>&1
    add_summary $b/optimize.log $?
    # the Toronto MHSc experiment on the biped, a few generations (the full run is an example)
    $py examples/python/biped_experiment.py --quick $b/biped_quick >$b/biped_quick.log 2>&1
    st=$?
    tail -n 1 $b/biped_quick.log | grep -q '^optimisation_wall_s = ' && ! grep -qi 'nan\|inf ' $b/biped_quick.log &&
        grep -q '^knee_rmse_tuned_deg_natural = ' $b/biped_quick.log && [ -s $b/biped_quick_gains.txt ]
    res "biped experiment (biped_experiment.py --quick)" $((st + $?))
    # the reflex walker's CMA-ES in process (WalkerCost over the shared object), two short generations
    shipped=$(cat data/*_params.txt | cksum)
    ${MAKE:-make} -s build/examples/reflex_walker >$b/reflex_quick.build.log 2>&1 &&
        $py examples/python/reflex_optimize.py --quick --pool 2 --by-distance >$b/reflex_quick.log 2>&1
    st=$?
    grep -q '^walked_20s_run_s = ' $b/reflex_quick.log && ! grep -qi 'nan\|inf ' $b/reflex_quick.log &&
        [ -s build/walker_params_quick.txt ]
    res "reflex walker optimisation (reflex_optimize.py --quick)" $((st + $?))
    # the search writes under build/ and leaves the shipped parameter files as they were
    $py examples/python/reflex_optimize.py --stages 1:1 --pool 1 >$b/reflex_default_out.log 2>&1 &&
        grep -q '^parameters_file = build/walker_params.txt$' $b/reflex_default_out.log &&
        [ "$(cat data/*_params.txt | cksum)" = "$shipped" ]
    res "reflex_optimize.py writes build/ by default, data/ untouched" $?
    # deterministic for a seed: a second run (serial this time) finds the same parameters
    grep -v "^#" build/walker_params_quick.txt >$b/walker_params_quick.1
    $py examples/python/reflex_optimize.py --quick --pool 1 --by-distance >$b/reflex_quick2.log 2>&1 &&
        grep -v "^#" build/walker_params_quick.txt | cmp -s - $b/walker_params_quick.1
    res "reflex walker optimisation: the same seed gives the same parameters (pool and serial)" $?
    # the WalkMECH amputee's terms and the two-precision mean: a one-generation search of 1 s
    # runs that names them in its file's header (their values: tests/python/test_optimize.py)
    $py examples/python/reflex_optimize.py --walkmech --stages 1:1 --pool 1 --device 0.1 --speed 1 --float \
        --out build/amputee_walkmech_params_quick.txt >$b/reflex_walkmech_quick.log 2>&1 &&
        grep -q -- '--walkmech --device 0.1 --speed 1 --float' build/amputee_walkmech_params_quick.txt &&
        grep -q '^walked_20s_run_s = ' $b/reflex_walkmech_quick.log
    res "reflex_optimize.py --walkmech --device --speed --float (one generation)" $?
    # the CMG's fall-gain search on the trip scan: one generation of four, written to build/
    # (data/ untouched)
    shipped=$(cat data/*.txt | cksum)
    $py examples/python/fall_search.py --quick --pool 2 --out build/fall_gains_quick.txt >$b/fall_quick.log 2>&1 &&
        grep -q '^fall_search_trips = 24$' $b/fall_quick.log && grep -q '^kps ' build/fall_gains_quick.txt &&
        grep -q '^fall_search_printed_recovered = 0$' $b/fall_quick.log &&
        [ "$(cat data/*.txt | cksum)" = "$shipped" ]
    res "fall_search.py --quick (CMA-ES on the CMG's fall gains, one generation)" $?
    if command -v mpirun >/dev/null 2>&1 && $py -c 'import mpi4py' 2>/dev/null; then
        timeout 300 mpirun --allow-run-as-root --oversubscribe -np 2 $py tests/python/test_optimize.py --mpi \
            >$b/optimize_mpi.log 2>&1
        st=$?
        tail -n 1 $b/optimize_mpi.log | grep -q ', 0 failed$' && [ $st = 0 ]
        res "CMA-ES over MPI (mpirun -np 2) = serial" $?
    else
        echo "SKIP python MPI: openmpi-bin or python3-mpi4py not installed"
    fi
else
    echo "SKIP python optimisation: python3-cmaes not installed"
fi
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
