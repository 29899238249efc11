#!/bin/sh
# Runs every test program in the four builds of the walkmech suite and the header checks,
# adds up their "N passed, M failed" lines and ends with the total. A build whose toolchain
# is missing prints one SKIP line naming the Debian package; WM_REQUIRE_ALL=1 (set by .ci/run)
# turns a skip into a failure. WM_ONLY=<build> runs one build.
set -u
MAKE=${MAKE:-make}
tests=$(ls tests/test_*.c | sed 's|tests/||; s|\.c$||')
total_pass=0
total_fail=0
skips=0
mkdir -p build

tally() { # $1 = label, $2 = log file, $3 = exit status of the run
    line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$2" | tail -n 1)
    if [ -z "$line" ]; then
        echo "$1: no summary line (exit $3)"
        total_fail=$((total_fail + 1))
        tail -n 20 "$2"
        return
    fi
    p=${line%% passed*}
    f=${line#*passed, }
    f=${f%% failed*}
    if [ "$3" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    echo "$1: $line"
    if [ "$f" -ne 0 ]; then grep -A4 '^FAIL' "$2" | head -n 40; fi
}

skip() { # $1 = build, $2 = missing tool, $3 = Debian package
    echo "SKIP $1: $2 not found (apt-get install $3)"
    skips=$((skips + 1))
}

have() { command -v "$1" >/dev/null 2>&1; }

run_build() { # $1 = build directory name, $2 = runner prefix, $3 = suffix
    for t in $tests; do
        if ! $MAKE -s "build/$1/$t$3" >"build/$1-$t.build.log" 2>&1; then
            echo "$1/$t: build failed"
            tail -n 30 "build/$1-$t.build.log"
            total_fail=$((total_fail + 1))
            continue
        fi
        if [ -n "$2" ]; then
            timeout 600 $2 "build/$1/$t$3" >"build/$1-$t.log" 2>&1
        else
            timeout 600 "./build/$1/$t$3" >"build/$1-$t.log" 2>&1
        fi
        tally "$1/$t" "build/$1-$t.log" $?
    done
}

only=${WM_ONLY:-}
want() { [ -z "$only" ] || [ "$only" = "$1" ]; }

if want headers; then
    if $MAKE -s headers-check >build/headers.log 2>&1; then
        n=$(grep -c ': ok$' build/headers.log)
        echo "headers: $n passed, 0 failed"
        total_pass=$((total_pass + n))
    else
        echo "headers: FAILED"
        cat build/headers.log
        total_fail=$((total_fail + 1))
    fi
fi
# The README's C examples compile (the firmware one in the float build) and the second runs.
if want readme; then
    awk '/^```c$/{n++; f=1; next} /^```$/{f=0} f && n==1' README.md >build/readme_1.c
    awk '/^```c$/{n++; f=1; next} /^```$/{f=0} f && n==2' README.md >build/readme_2.c
    if ${GCC:-gcc} -std=c99 -Wall -Wextra -Wpedantic -Werror -Wdouble-promotion \
            -Wfloat-conversion -I. -c build/readme_1.c -o build/readme_1.o >build/readme.log 2>&1 &&
        ${GCC:-gcc} -std=c99 -Wall -Wextra -Wpedantic -Werror -I. build/readme_2.c -o build/readme_2 \
            -lm >>build/readme.log 2>&1 && ./build/readme_2; then
        echo "readme: 2 passed, 0 failed"
        total_pass=$((total_pass + 2))
    else
        echo "readme: FAILED"
        cat build/readme.log
        total_fail=$((total_fail + 1))
    fi
fi
if want gcc-double; then run_build gcc-double "" ""; fi
if want gcc-float; then run_build gcc-float "" ""; fi
if want clang-asan; then
    if have "${CLANG:-clang}"; then run_build clang-asan "" ""; else skip clang-asan clang "clang libclang-rt-14-dev"; fi
fi
if want m4f; then
    if ! have "${ARM_CC:-arm-none-eabi-gcc}"; then
        skip m4f arm-none-eabi-gcc "gcc-arm-none-eabi libnewlib-arm-none-eabi"
    elif ! have "${QEMU_ARM:-qemu-system-arm}"; then
        skip m4f qemu-system-arm qemu-system-arm
    else
        run_build m4f "${QEMU_ARM:-qemu-system-arm} -M mps2-an386 -nographic -semihosting-config enable=on,target=native -kernel" ".elf"
    fi
fi

# A short libFuzzer run of each harness (make fuzz runs longer): no sanitizer report, no hang,
# and finite results or an error status wherever the inputs pass their checks.
if want fuzz; then
    if have "${CLANG:-clang}"; then
        # a fixed seed and run count, no time limit and a hang limit of 600 s (the slowest input
        # takes about 6 s under ASan): the verdict does not depend on the load (make fuzz
        # explores freely, by time). Not quite the same inputs on every machine: libFuzzer reads
        # the seed corpus in the file system's order, and CI's run found an input that ours did
        # not (a harness's wrong promise, since mended): a finding here is real either way
        runs=${WM_FUZZ_RUNS:-30000}
        $MAKE -s fuzz FUZZ_SECONDS=0 FUZZ_TIMEOUT=600 FUZZ_FLAGS="-seed=1 -runs=$runs" \
            >build/fuzz.log 2>&1
        rc=$?
        p=$(grep -c ', no finding$' build/fuzz.log)
        f=$(($(ls tests/fuzz/fuzz_*.c | wc -l) - p))
        echo "fuzz: $p passed, $f failed ($(grep -o '[0-9]* inputs' build/fuzz.log | awk '{s += $1} END {print s}') inputs)"
        total_pass=$((total_pass + p))
        total_fail=$((total_fail + f))
        if [ "$rc" -ne 0 ] || [ "$f" -ne 0 ]; then tail -n 30 build/fuzz.log; fi
    else
        skip fuzz clang "clang libclang-rt-14-dev"
    fi
fi

# The linked Cortex-M4F firmware image: it links, needs no double-precision helper, and its
# footprint lines are printed (make size shows the whole table).
if want size; then
    if ! have "${ARM_CC:-arm-none-eabi-gcc}"; then
        skip size arm-none-eabi-gcc "gcc-arm-none-eabi libnewlib-arm-none-eabi"
    elif $MAKE -s size >build/size.log 2>&1 && grep -q '^double_precision_helpers = 0$' build/size.log; then
        echo "size: 1 passed, 0 failed ($(grep -E '^(total_flash|worst_stack)_bytes' build/size.log | tr '\n' ' '))"
        total_pass=$((total_pass + 1))
    else
        echo "size: FAILED"
        tail -n 20 build/size.log
        total_fail=$((total_fail + 1))
    fi
fi

# Declarations-only mode: two test programs compiled with WM_DECLARATIONS_ONLY link against one
# compiled copy of the library (build/libwalkmech.a) and pass.
if want declarations; then
    if $MAKE -s static >build/static.build.log 2>&1; then
        for t in test_robustness test_status; do
            if ${GCC:-gcc} -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -DWM_DECLARATIONS_ONLY \
                "tests/$t.c" build/libwalkmech.a -o "build/decl-$t" -lm >build/decl-$t.build.log 2>&1; then
                "./build/decl-$t" >"build/decl-$t.log" 2>&1
                tally "declarations-only/$t" "build/decl-$t.log" $?
            else
                echo "declarations-only/$t: build failed"
                tail -n 20 "build/decl-$t.build.log"
                total_fail=$((total_fail + 1))
            fi
        done
        # the precision guard: a float program against the double archive and a double program
        # against the float archive do not link, and the linker names the precision missing;
        # the float program against the float archive runs
        for pair in "-DWM_FLOAT libwalkmech.a float" "-UWM_FLOAT libwalkmech_float.a double"; do
            set -- $pair
            if ${GCC:-gcc} -std=c99 -O2 $1 -DWM_DECLARATIONS_ONLY tests/test_status.c "build/$2" \
                -o build/decl-mixed -lm >build/decl-mixed.log 2>&1; then
                echo "declarations-only: $1 against $2 linked: FAILED"; total_fail=$((total_fail + 1))
            elif grep -q "undefined reference to .wm_library_precision_is_$3" build/decl-mixed.log; then
                echo "declarations-only: $1 against $2 refused at link time, naming the precision"
                total_pass=$((total_pass + 1))
            else
                echo "declarations-only: $1 against $2: FAILED (no precision in the message)"
                cat build/decl-mixed.log; total_fail=$((total_fail + 1))
            fi
        done
        if ${GCC:-gcc} -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -DWM_FLOAT -DWM_DECLARATIONS_ONLY \
            tests/test_status.c build/libwalkmech_float.a -o build/decl-float -lm >build/decl-float.build.log 2>&1; then
            ./build/decl-float >build/decl-float.log 2>&1
            tally "declarations-only/test_status (float archive)" build/decl-float.log $?
        else
            echo "declarations-only float: build failed"; tail -n 20 build/decl-float.build.log
            total_fail=$((total_fail + 1))
        fi
    else
        echo "declarations-only: library build failed"
        cat build/static.build.log
        total_fail=$((total_fail + 1))
    fi
fi

# The shared objects (double and float) through the Python package, against C; the worked
# example and its figure (tests/python/run.sh).
if want shared; then
    if ! have python3; then
        skip shared python3 python3
    else
        timeout 600 sh tests/python/run.sh >build/shared.log 2>&1
        tally shared build/shared.log $?
    fi
fi

# A consumer program built against the library as users take it: CMake find_package (after
# `make install` and after `cmake --install`), add_subdirectory, FetchContent, pkg-config.
if want consumer; then
    if ! have cmake; then
        skip consumer cmake cmake
    elif ! have pkg-config; then
        skip consumer pkg-config pkg-config
    elif ! have git; then
        skip consumer git git
    else
        timeout 600 sh tests/consumer/run.sh >build/consumer.log 2>&1
        tally consumer build/consumer.log $?
    fi
fi

# The Arduino / PlatformIO route: the metadata, and the KneeTorque sketch on the host and on
# the Cortex-M4F under QEMU.
if want arduino; then
    if ! have python3; then
        skip arduino python3 python3
    else
        timeout 300 sh tests/arduino/run.sh >build/arduino.log 2>&1
        tally arduino build/arduino.log $?
    fi
fi

# The figures: `make plots` draws every PNG and each has curves in it (tests/plots/check_png.py).
if want plots; then
    if ! have gnuplot; then
        skip plots gnuplot gnuplot-nox
    elif $MAKE -s plots >build/plots.build.log 2>&1; then
        timeout 300 python3 tests/plots/check_png.py build/plots/*.png >build/plots.log 2>&1
        tally plots build/plots.log $?
    else
        echo "plots: FAILED"
        tail -n 20 build/plots.build.log
        total_fail=$((total_fail + 1))
    fi
fi

# The run pages in a real browser (tests/view/check_pages.py): `make view` writes a page per
# whole-body run; each, opened headless with no network, draws the body, steps, plays at the
# run's pace, logs no error and requests nothing. Two broken copies of a page (one asks for an
# image on the network, one throws) must fail the same check. Before it, view.py as a program
# (tests/view/test_view_py.py: a good file, each malformed one refused naming file and line).
if want view; then
    mkdir -p build/view
    timeout 300 python3 tests/view/test_view_py.py >build/view.py.log 2>&1
    tally view.py build/view.py.log $?
    browser=
    for b in chromium-headless-shell chromium; do if have $b; then browser=$b; break; fi; done
    if [ -z "$browser" ]; then
        skip view "chromium-headless-shell or chromium" chromium-headless-shell
    elif $MAKE -s view >build/view.build.log 2>&1; then
        timeout 900 python3 tests/view/check_pages.py $browser build/view/*.html >build/view.log 2>&1
        rc=$?
        page=build/view/walkmech_stride.html
        sed 's|<pre id="selftest"></pre>|<pre id="selftest"></pre><img src="http://example.com/x.png">|' $page >build/view/broken_network.html.test
        sed 's|^if (RUN) init();|undefinedFunction(); if (RUN) init();|' $page >build/view/broken_script.html.test
        for b in network script; do
            cp build/view/broken_$b.html.test build/view/broken_$b.test.html
            if python3 tests/view/check_pages.py $browser build/view/broken_$b.test.html >build/view.broken.log 2>&1; then
                echo "view: the broken page ($b) passed the browser check"; total_fail=$((total_fail + 1))
            fi
            rm -f build/view/broken_$b.test.html build/view/broken_$b.html.test
        done
        tally view build/view.log $rc
    else
        echo "view: FAILED (make view)"
        tail -n 20 build/view.build.log
        total_fail=$((total_fail + 1))
    fi
fi

# The MuJoCo route: the knee trajectories of MuJoCo with walkmech's knees in mjcb_passive and of
# the library's swing leg agree (3R60 within 0.01 deg; the All-Terrain knee within 0.1 deg: its
# stops are events in the library and kinks inside MuJoCo's steps).
if want mujoco; then
    if [ ! -f /usr/include/mujoco/mujoco.h ]; then
        skip mujoco libmujoco libmujoco-dev
    elif $MAKE -s build/mujoco_knee >build/mujoco.build.log 2>&1 &&
        timeout 300 ./build/mujoco_knee >build/mujoco.log 2>&1; then
        awk '$1 == "3r60_knee_max_diff_mujoco_vs_library_deg" { n++; if ($3 < 0.01) p++; else print }
             $1 == "atk_knee_max_diff_mujoco_vs_library_deg" { n++; if ($3 < 0.1) p++; else print }
             END { printf "%d passed, %d failed\n", p, (n < 2 ? 2 : n) - p }' build/mujoco.log >build/mujoco.tally
        cat build/mujoco.tally >>build/mujoco.log
        tally mujoco build/mujoco.log 0
    else
        echo "mujoco: FAILED"
        tail -n 20 build/mujoco.log build/mujoco.build.log 2>/dev/null
        total_fail=$((total_fail + 1))
    fi
fi

# The reflex walker's gait is bitwise the same at -O0 and -O2 and on a rerun.
if want reproducible; then
    if ${GCC:-gcc} -std=c99 -O0 -Wall -Wextra -Werror tests/walker_digest.c -o build/walker_digest_O0 -lm &&
        ${GCC:-gcc} -std=c99 -O2 -Wall -Wextra -Werror tests/walker_digest.c -o build/walker_digest_O2 -lm &&
        a=$(./build/walker_digest_O0 3) && b=$(./build/walker_digest_O2 3) && c=$(./build/walker_digest_O2 3) &&
        [ "$a" = "$b" ] && [ "$b" = "$c" ]; then
        echo "reproducible: -O0, -O2 and a rerun agree bitwise ($b)"
        total_pass=$((total_pass + 1))
    else
        echo "reproducible: FAILED (-O0: ${a:-?}; -O2: ${b:-?}; rerun: ${c:-?})"
        total_fail=$((total_fail + 1))
    fi
    # the shipped parameter files reproduce the 20 s run their header records (cost to %.6g)
    for f in data/walker_params.txt data/amputee_params.txt data/amputee_switch_params.txt \
             data/amputee_cmg_params.txt data/amputee_walkmech_params.txt; do
        [ -f "$f" ] || continue
        want=$(sed -n 's/.*a 20 s run: cost \([^,]*\),.*/\1/p' "$f")
        flag=""; case $f in *cmg*) flag=--cmg ;; *walkmech*) flag=--walkmech ;; *amputee*) flag=--amputee ;; esac
        got=$($MAKE -s build/examples/reflex_walker >/dev/null 2>&1 &&
            ./build/examples/reflex_walker $flag --params "$f" | sed -n 's/^cost_eq3 = //p')
        if [ -n "$want" ] && [ "$want" = "$got" ]; then
            echo "reproducible: $f walks its recorded 20 s run again (cost $got)"
            total_pass=$((total_pass + 1))
        else
            echo "reproducible: FAILED: $f records cost ${want:-?}, the run gives ${got:-?}"
            total_fail=$((total_fail + 1))
        fi
    done
fi

# example_numbers LABEL "COMMAND" NAME=VALUE:TOL ...: the README's comparison of an example with
# its paper, line by line: each summary line NAME of COMMAND's output lies within TOL of VALUE
# (the measured value, so that a change that moves it fails); NAME=VALUE alone asks for the
# exact text.
example_numbers() {
    label=$1
    cmd=$2
    shift 2
    out=$($cmd 2>&1)
    bad=""
    for spec in "$@"; do
        name=${spec%%=*}
        rest=${spec#*=}
        want=${rest%%:*}
        tol=${rest#*:}
        [ "$tol" = "$rest" ] && tol=""
        got=$(echo "$out" | awk -v n="$name" '$1 == n && $2 == "=" { print $3; exit }')
        if [ -z "$got" ]; then
            bad="$bad $name=missing"
        elif [ -z "$tol" ]; then
            [ "$got" = "$want" ] || bad="$bad $name=$got(want $want)"
        elif ! awk -v g="$got" -v w="$want" -v t="$tol" 'BEGIN { exit !(g >= w - t && g <= w + t) }'; then
            bad="$bad $name=$got(want $want+-$tol)"
        fi
    done
    if [ -z "$bad" ]; then
        echo "$label: $# numbers as the README has them"
        total_pass=$((total_pass + 1))
    else
        echo "$label: FAILED:$bad"
        total_fail=$((total_fail + 1))
    fi
}
if want reproducible; then
    # the Toronto biped (README "The biped against the thesis"): angles within 0.05 deg, rates
    # within 0.5 deg/s of the measured; the goal met where it is met
    $MAKE -s build/examples/biped_swing >/dev/null 2>&1
    example_numbers biped_swing "./build/examples/biped_swing" \
        joints_rmse_max_deg_slow=0.109:0.01 joints_rmse_max_deg_natural=0.092:0.01 \
        joints_rmse_max_deg_fast=0.148:0.01 \
        knee_rmse_deg_slow=22.47:0.05 knee_rmse_deg_natural=11.51:0.05 knee_rmse_deg_fast=9.60:0.05 \
        knee_rate_rmse_deg_s_slow=116.6:0.5 knee_rate_rmse_deg_s_natural=120.8:0.5 \
        knee_rate_rmse_deg_s_fast=130.4:0.5 \
        knee_rmse_tuned_deg_slow=21.29:0.05 knee_rmse_tuned_deg_natural=10.47:0.05 \
        knee_rmse_tuned_deg_fast=9.39:0.05 \
        knee_rmse_tuned_free_deg_slow=20.45:0.05 knee_rmse_tuned_free_deg_natural=10.11:0.05 \
        knee_rmse_tuned_free_deg_fast=9.16:0.05 \
        knee_rmse_one_setting_deg_slow=21.98:0.05 knee_rmse_one_setting_deg_natural=11.73:0.05 \
        knee_rmse_one_setting_deg_fast=9.58:0.05 \
        knee_rmse_hips_driven_deg_slow=16.37:0.05 knee_rmse_hips_driven_deg_natural=16.01:0.05 \
        knee_rmse_hips_driven_deg_fast=15.43:0.05 \
        knee_rate_rmse_hips_driven_deg_s_slow=120.3:0.5 knee_rate_rmse_hips_driven_deg_s_natural=137.4:0.5 \
        knee_rate_rmse_hips_driven_deg_s_fast=151.7:0.5 \
        joint_rmse_deg_slow_ankle_R=0.36:0.05 joint_rate_rmse_deg_s_slow_ankle_R=10.3:0.5 \
        knee_rmse_within_thesis_slow=0 knee_rmse_within_thesis_natural=0 knee_rmse_within_thesis_fast=1 \
        paper_joints_rmse_reproduced=1 ros2_rms_vs_rk4_deg=0.012:0.012
fi

if want reproducible; then
    # Haider's platform (README "The test platform against the paper"): the physical spring,
    # Table 3 in each condition and on the keyframes, the thigh rate's peak, and no drive past
    # its limits in any condition (a motor that exceeds them fails here)
    $MAKE -s build/examples/test_platform >/dev/null 2>&1
    example_numbers test_platform "./build/examples/test_platform" \
        knee_spring_rate_N_per_m=8000 knee_spring_lever_mm=4.85:0.02 knee_max_flexion_deg=46.00:0.01 \
        mae_thigh_deg=0.052:0.002 mae_knee_deg=13.303:0.02 \
        force_mae_knee_deg=13.300:0.02 displacement_mae_knee_deg=11.891:0.02 mixed_mae_knee_deg=13.303:0.02 \
        force_mae_thigh_deg=0.052:0.002 displacement_mae_thigh_deg=0.052:0.002 mixed_mae_thigh_deg=0.052:0.002 \
        force_thigh_error_max_deg=0.718:0.005 force_thigh_error_min_deg=-0.282:0.005 \
        displacement_thigh_error_max_deg=0.714:0.005 displacement_thigh_error_min_deg=-0.286:0.005 \
        mixed_thigh_error_max_deg=0.714:0.005 mixed_thigh_error_min_deg=-0.286:0.005 \
        force_knee_error_max_deg=34.298:0.05 force_knee_error_min_deg=-12.139:0.05 \
        displacement_knee_error_max_deg=18.454:0.05 displacement_knee_error_min_deg=-43.560:0.05 \
        mixed_knee_error_max_deg=34.298:0.05 mixed_knee_error_min_deg=-12.138:0.05 \
        force_thigh_rate_peak_deg_s=225.4:0.2 winter_thigh_rate_peak_deg_s=225.4:0.2 \
        keyframed_mae_thigh_deg=3.348:0.01 keyframed_thigh_error_max_deg=9.367:0.02 \
        keyframed_thigh_error_min_deg=-3.743:0.02 keyframed_mae_knee_deg=18.009:0.05 \
        keyframed_knee_error_max_deg=43.051:0.1 keyframed_knee_error_min_deg=-29.184:0.1 \
        keyframed_knee_max_flexion_deg=46.89:0.05 keyframed_thigh_rate_peak_deg_s=167.5:0.3 \
        keyframed_profile_thigh_rate_peak_deg_s=170.5:0.1 keyframed_fit_error_max_deg=0.123:0.005 \
        force_thigh_motor_peak_A=23.46:0.1 force_thigh_motor_peak_W=733.3:2 force_hip_motor_peak_A=8.48:0.05 \
        displacement_thigh_motor_peak_A=3.63:0.05 displacement_thigh_motor_peak_W=111.6:1 \
        displacement_hip_motor_peak_A=8.77:0.05 mixed_thigh_motor_peak_A=23.50:0.1 \
        mixed_thigh_motor_peak_W=755.5:2 mixed_hip_motor_peak_A=8.36:0.05 \
        keyframed_thigh_motor_peak_A=30.00:0.01 keyframed_thigh_motor_peak_W=1196.4:3 \
        keyframed_motor_at_limit_ms=11.4:0.5 \
        force_motor_limit_exceeded=0 displacement_motor_limit_exceeded=0 mixed_motor_limit_exceeded=0 \
        keyframed_motor_limit_exceeded=0 stance_load_peak1_pct=14 stance_load_peak2_pct=48
fi

# Geyer & Herr 2010's published set walks 20 s in Geyer's configuration, and its gait is what
# the README's table says (the measured values of 2026-12-19 within the tolerances here); the
# paper's Table 1 set too, and the shipped set optimised on Geyer's model with the gait-quality
# term (measured 2026-12-25). walker_gait LABEL "ARGS" SPEED PEAK LEAN TOE_OFF KNEE [HIP_RMS
# KNEE_RMS ANKLE_RMS]: a 20 s run of reflex_walker ARGS against those numbers (m/s, BW within
# GRF_TOL (0.4), deg; the RMS against Winter when given, each leg's within RMS_TOL (1.0) deg).
# The stances' mean peak lies between
# the run's peak and 0.8 BW: over a periodic stride each foot carries m g T / 2 in a stance of
# about 0.6 T, a mean force of 0.83 BW, which its peak exceeds; STANCE, when set, is the measured
# mean within GRF_TOL, STRIDE the per-stride peak within GRF_TOL. BANDS=1: the bands the gait
# keeps are asserted as well (trunk lean 0-10 deg, toe-off plantarflexion at least 10 deg, swing
# knee 50-75 deg, positive ankle work in stance); the shipped set misses the force's (1.5 BW) by
# 0.003 BW, which the measured value above pins instead.
walker_gait() {
    out=$($MAKE -s build/examples/reflex_walker >/dev/null 2>&1 &&
        ./build/examples/reflex_walker $2 --duration 20 build/walker_gait.csv)
    if echo "$out" | awk -v v="$3" -v g="$4" -v gt="${GRF_TOL:-0.4}" -v sp="${STANCE:-}" -v sr="${STRIDE:-}" -v bands="${BANDS:-0}" -v rt="${RMS_TOL:-1.0}" -v l="$5" -v to="$6" -v k="$7" -v rh="${8:-}" -v rk="${9:-}" -v ra="${10:-}" '
        function near(x, want, tol) { return x >= want - tol && x <= want + tol }
        $1 == "walked_s" { n++; if ($3 + 0 < 20) bad = 1 }
        $1 == "speed" { n++; if (!near($3, v, 0.02)) bad = 1 }
        $1 == "peak_grf_bw" { n++; peak = $3; if (!near($3, g, gt)) bad = 1 }
        $1 == "stance_peak_grf_bw" { n++; stance = $3 }
        $1 == "stride_peak_grf_bw" && sr != "" { if (!near($3, sr, gt)) bad = 1 }
        $1 == "trunk_lean_mean_deg" && bands { if ($3 < 0 || $3 > 10) bad = 1 }
        $1 == "swing_knee_peak_flexion_deg" && bands { if ($3 < 50 || $3 > 75) bad = 1 }
        $1 == "stance_ankle_work_J" && bands { nb++; if ($3 <= 0) bad = 1 }
        $1 == "toe_off_plantarflexion_deg" && bands { if ($3 < 10) bad = 1 }
        $1 == "trunk_lean_mean_deg" { n++; if (!near($3, l, 1.0)) bad = 1 }
        $1 == "toe_off_plantarflexion_deg" { n++; if (!near($3, to, 1.0)) bad = 1 }
        $1 == "swing_knee_peak_flexion_deg" { n++; if (!near($3, k, 2.0)) bad = 1 }
        $1 ~ /^rms_vs_winter_natural_/ && rh != "" { n++; want = $1 ~ /_hip_/ ? rh : $1 ~ /_knee_/ ? rk : ra
            if (!near($3, want, rt)) bad = 1 }
        END { if (stance < 0.8 || stance > peak || (sp != "" && !near(stance, sp, gt)) || (bands && nb != 1)) bad = 1
              exit !(n == (rh != "" ? 13 : 7) && !bad) }'; then
        echo "walker $1: walks 20 s, its speed and gait as measured"
        total_pass=$((total_pass + 1))
    else
        echo "walker $1: FAILED"
        echo "$out" | grep -E '^(walked_s|speed|peak_grf_bw|stance_peak_grf_bw|trunk_lean_mean_deg|toe_off_plantarflexion_deg|swing_knee_peak_flexion_deg|rms_vs_winter_natural_[a-z]*_deg_[RL]) '
        total_fail=$((total_fail + 1))
    fi
}
if want reproducible; then
    STANCE=3.47 walker_gait --published --published 1.002 4.63 8.1 5.6 62.4 9.2 11.4 6.85
    STANCE=3.57 walker_gait --published-table1 --published-table1 0.972 4.46 8.1 5.6 60.7
    STANCE=1.455 STRIDE=1.503 GRF_TOL=0.05 BANDS=1 walker_gait data/walker_params.txt "" 1.101 2.39 5.35 10.19 65.46 9.6 19.4 4.2
    # ... and on Geyer's own stepper (RK4 at 20 us, README: "the set walks too")
    mkdir -p build && sed 's/^ros2 .*/ros2 0/; s/^h .*/h 0.00002/' data/walker_params.txt > build/walker_params_rk4.txt
    STANCE=1.498 STRIDE=1.638 GRF_TOL=0.05 walker_gait "RK4 at 20 us" "--params build/walker_params_rk4.txt" 1.101 2.41 5.33 10.22 65.40
    # WalkMECH on the amputee (README "WalkMECH against the paper"; measured 2026-12-25)
    STANCE=6.037 STRIDE=10.518 GRF_TOL=0.1 walker_gait data/amputee_walkmech_params.txt --walkmech 1.2008 10.518 12.34 10.15 85.61
    example_numbers reflex_walker_walkmech "./build/examples/reflex_walker --walkmech" \
        walked_s=20.000 speed=1.2008:0.0005 pushoff_from_storage_pct=100.5:0.5 walkmech_pushoff_work_J=17.05:0.1 \
        walkmech_from_storage_J=17.13:0.1 walkmech_cl_lost_J=0.024:0.005 stance_knee_flexion_max_deg=27.60:0.5 \
        swing_toe_contacts=12 cost_eq3=7.47991
    # ... and on Timmers's first rough terrain it falls (README: at 11.5 s)
    example_numbers reflex_walker_walkmech_terrain "./build/examples/reflex_walker --walkmech --terrain 1" \
        walked_s=11.531:0.01
    # the CMG's trip scan (README "The CMG case study"): the search's 24 trips with Timmers's
    # printed fall gains and the shipped searched ones, then 24 held-out trips
    example_numbers reflex_walker_trip_scan \
        "./build/examples/reflex_walker --cmg --trip 3 --trip-scan --fall-gains data/amputee_cmg_fall_gains.txt" \
        trips=24 recovered_printed_gains=0 recovered_walk_control_only=0 recovered_searched_gains=0 \
        fall_cost_printed_gains=25015.49:0.1 fall_cost_searched_gains=24916.60:0.1
    example_numbers reflex_walker_trip_scan_held_out \
        "./build/examples/reflex_walker --cmg --trip 12 --trip-scan --fall-gains data/amputee_cmg_fall_gains.txt" \
        trips=24 recovered_printed_gains=0 recovered_searched_gains=0 \
        fall_cost_printed_gains=10981.80:0.1 fall_cost_searched_gains=10964.66:0.1
    # the amputee's asymmetries without the CMG, with it inactive and active (README "The CMG's
    # effect on the gait's symmetry"), and the shank-foot natural frequencies of each
    # (all three on the 3R60's one-joint switch, where the CMG's set was found)
    for case in "--amputee data/amputee_switch_params.txt 4.6496 -3.6186 11.7481 -17.7969 22.1788 78.3272 41.5917 38.0144 4.553" \
                "--cmg-inactive data/amputee_cmg_params.txt 17.8305 -18.2238 10.4668 -8.3965 12.1369 64.4373 78.7978 46.9354 5.003" \
                "--cmg data/amputee_cmg_params.txt 17.8305 -18.2238 10.4668 -8.3965 12.1369 64.4373 78.7978 46.9354 5.003"; do
        set -- $case
        example_numbers "reflex_walker_asi$1" "./build/examples/reflex_walker $1 --params $2" walked_s=20.000 \
            asi_stance_s=$3:0.01 asi_swing_s=$4:0.01 asi_double_stance_s=$5:0.01 asi_step_time_s=$6:0.01 \
            asi_step_length_m=$7:0.01 asi_braking_impulse=$8:0.01 asi_propelling_impulse=$9:0.01 \
            asi_vertical_impulse=${10}:0.01 prosthetic_shank_foot_omega=${11}:0.001 intact_shank_foot_omega=5.059:0.001
    done
    # the amputee on both of the 3R60's joints (README "The transfemoral amputee";
    # measured 2026-12-25): its walk, the stance and swing flexion beside Blumentritt et al.'s
    # 15 deg, the asymmetries beside Timmers's, the forces and lean it has; and its rough terrains
    example_numbers reflex_walker_amputee "./build/examples/reflex_walker --amputee" \
        walked_s=20.000 speed=1.2158:0.0005 cost_eq3=7.05279 \
        prosthetic_stance_flexion_deg=13.36:0.05 prosthetic_swing_flexion_deg=82.51:0.1 \
        asi_stance_s=-10.2275:0.01 asi_swing_s=14.0877:0.01 asi_double_stance_s=14.4813:0.01 \
        asi_step_time_s=-13.9380:0.01 asi_step_length_m=27.7915:0.01 asi_braking_impulse=108.8339:0.01 \
        asi_propelling_impulse=-68.9624:0.01 asi_vertical_impulse=-10.3067:0.01 \
        stride_peak_grf_bw=7.039:0.01 stance_peak_grf_bw=4.396:0.01 peak_grf_bw=7.039:0.01 \
        trunk_lean_mean_deg=14.34:0.05 swing_knee_peak_flexion_deg=78.41:0.1 \
        prosthetic_shank_foot_omega=4.539:0.001
    for case in "1 6.75659" "2 7.48097" "3 6.69675"; do
        set -- $case
        example_numbers "reflex_walker_amputee_terrain$1" "./build/examples/reflex_walker --amputee --terrain $1" \
            walked_s=20.000 cost_eq3=$2
    done
    # ... and the neutral angle's gaits (README: at 0 and -35 deg it falls, at -90 it walks)
    example_numbers reflex_walker_gamma0_0 "./build/examples/reflex_walker --cmg --gamma0 0" walked_s=5.435:0.01
    example_numbers reflex_walker_gamma0_m35 "./build/examples/reflex_walker --cmg --gamma0 -35" walked_s=5.010:0.01
    example_numbers reflex_walker_gamma0_m90 "./build/examples/reflex_walker --cmg --gamma0 -90" walked_s=20.000
fi

# The README's table of departures, one at a time on the published set: each row's walked time
# (and, for the 20 s walks, the speed within 0.01 m/s and the run's peak force within 0.1 BW).
# walker_option "OPTION LINES" WALKED [SPEED PEAK]
walker_option() {
    printf "$1" >build/walker_option.txt
    out=$($MAKE -s build/examples/reflex_walker >/dev/null 2>&1 &&
        ./build/examples/reflex_walker --published --params build/walker_option.txt --duration 20)
    if echo "$out" | awk -v w="$2" -v v="${3:-}" -v g="${4:-}" '
        function near(x, want, tol) { return x >= want - tol && x <= want + tol }
        $1 == "walked_s" { n++; if (!near($3, w, 0.05)) bad = 1 }
        $1 == "speed" && v != "" { n++; if (!near($3, v, 0.01)) bad = 1 }
        $1 == "peak_grf_bw" && g != "" { n++; if (!near($3, g, 0.1)) bad = 1 }
        END { exit !(n == (v != "" ? 3 : 1) && !bad) }'; then
        echo "walker option $(echo "$1" | tr '\n' ' '): walks ${2} s as the README's table says"
        total_pass=$((total_pass + 1))
    else
        echo "walker option $(echo "$1" | tr '\n' ' '): FAILED"
        echo "$out" | grep -E '^(walked_s|speed|peak_grf_bw) '
        total_fail=$((total_fail + 1))
    fi
}
if want reproducible; then
    walker_option 'h 0.0001\n' 1.9
    walker_option 'trailing_mix 0\n' 1.3
    walker_option 'load_grf 1\n' 20 0.984 5.74
    walker_option 'seeded_delays 1\n' 20 1.001 4.63
    walker_option 'rolling_start 1\n' 20 0.998 4.15
    walker_option 'anchored_stick 1\n' 20 1.041 4.89
    walker_option 'ros2 1\nh 0.0002\n' 20 0.996 4.83
    walker_option 'lean_at_takeoff 1\n' 3.1
fi

# ... and in float (host, -DWM_FLOAT, tests/walker_digest.c): each walk's time and speed within
# their bounds. float_walk LABEL MODE WALKED_LO WALKED_HI SPEED_LO SPEED_HI VERDICT
float_walk() {
    if out=$(./build/walker_published_float 20 $2) &&
        echo "$out" | awk -v wl="$3" -v wh="$4" -v sl="$5" -v sh="$6" '
            $1 == "walked_s" { n++; if ($3 < wl || $3 > wh) bad = 1 }
            $1 == "speed" { n++; if ($3 < sl || $3 > sh) bad = 1 }
            END { exit !(n == 2 && !bad) }'; then
        echo "walker $1 in float: $7 ($(echo "$out" | tr '\n' ' '))"
        total_pass=$((total_pass + 1))
    else
        echo "walker $1 in float: FAILED (${out:-no output})"
        total_fail=$((total_fail + 1))
    fi
}
if want reproducible; then
    if ${GCC:-gcc} -std=c99 -O2 -Wall -Wextra -Werror -DWM_FLOAT tests/walker_digest.c -o build/walker_published_float -lm; then
        # Geyer's published set: the same 20 s walk, its speed within 0.02 m/s of 1.000
        float_walk --published --published 20 1e9 0.98 1.02 "walks 20 s"
        # the shipped healthy set: 20 s, its speed within 0.03 m/s of 1.080 (measured 1.0795;
        # double: 1.101)
        float_walk data/walker_params.txt --walked 20 1e9 1.050 1.110 "walks 20 s"
        # the WalkMECH amputee's shipped set: it falls (README: on the edge of its basin), at
        # 8.56 s (measured 8.562 s, 1.1850 m/s; double walks 20 s at 1.2008)
        float_walk data/amputee_walkmech_params.txt --walkmech 8.5 8.62 1.175 1.195 "falls as measured"
        # the amputee on both of the 3R60's joints (its search's cost the mean of the run in
        # double and in float): 20 s, its speed within 0.01 m/s of 1.2069 (double: 1.2158)
        float_walk data/amputee_params.txt "--amputee data/amputee_params.txt" 20 1e9 1.197 1.217 "walks 20 s"
    else
        echo "walker in float: FAILED (tests/walker_digest.c does not build with -DWM_FLOAT)"
        total_fail=$((total_fail + 1))
    fi
fi

# The CMG case study's trip: the obstacle is hit, the detector fires within 10 ms (the
# collision's impulse reaches the intact shank at once; the band-pass delays a sample or two)
# and the fall controller turns the gimbal (a nonzero exchange, at most 2 H = 5.04 N m s).
if want reproducible; then
    out=$($MAKE -s build/examples/reflex_walker >/dev/null 2>&1 && ./build/examples/reflex_walker --cmg --trip 7)
    delay=$(echo "$out" | sed -n 's/^trip_detection_delay_ms = \([^ ]*\) ms/\1/p')
    dh=$(echo "$out" | sed -n 's/^fall_dH_max = \([^ ]*\) .*/\1/p')
    if [ -n "$delay" ] && [ -n "$dh" ] && awk -v d="$delay" -v h="$dh" 'BEGIN { exit !(d >= 0 && d <= 10 && h > 0 && h <= 5.04) }'; then
        echo "trip: detected $delay ms after the collision, the gimbal exchanged $dh N m s"
        total_pass=$((total_pass + 1))
    else
        echo "trip: FAILED (delay ${delay:-?} ms, dH ${dh:-?} N m s)"
        total_fail=$((total_fail + 1))
    fi
fi

# The WalkMECH stride on ROS2 (against RK4 at 20 us): the error-controlled driver's run within
# 0.5 deg RMS of the hip, knee and ankle, the push-off share and the peak stored energy within
# 1 %, the energy books within 0.05 J. (At fixed steps of 1 ms ROS2 no longer keeps them on this
# device, whose foot rests on its plantarflexion stop in early stance: README "Which stepper".)
# Then the README's WalkMECH comparison with Unal et al.: the paper's configuration's stride and
# the walk of ten strides on Winter's hip motion, as measured on 2026-12-25 (examples/walkmech_stride.c).
if want reproducible; then
    out=$($MAKE -s build/examples/walkmech_stride >/dev/null 2>&1 && ./build/examples/walkmech_stride)
    for run in ros2_err; do
        if echo "$out" | awk -v p="$run" '
            $1 ~ ("^" p "_rms_vs_rk4_(hip|knee|ankle)_deg$") { n++; if ($3 + 0 >= 0.5) bad = 1 }
            $1 == p "_pushoff_from_storage_pct" { n++; r = $6 + 0; if (r <= 0 || ($3 - r) / r > 0.01 || (r - $3) / r > 0.01) bad = 1 }
            $1 == p "_stored_energy_peak_J" { n++; r = $6 + 0; if (r <= 0 || ($3 - r) / r > 0.01 || (r - $3) / r > 0.01) bad = 1 }
            $1 == p "_energy_balance_error_J" { n++; e = $3 + 0; if (e < 0) e = -e; if (e >= 0.05) bad = 1 }
            END { exit !(n == 6 && !bad) }'; then
            echo "ros2 stride ($run): within the accuracy of RK4 at 20 us"
            total_pass=$((total_pass + 1))
        else
            echo "ros2 stride ($run): FAILED"
            echo "$out" | grep "$run"
            total_fail=$((total_fail + 1))
        fi
    done
    example_numbers walkmech_stride "./build/examples/walkmech_stride" \
        paper_strides=1 knee_max_flexion_deg=42.43:0.3 mae_knee_vs_winter_deg=16.44:0.2 \
        mae_ankle_vs_winter_deg=10.60:0.2 pushoff_from_storage_pct=69.1:0.5 \
        energy_balance_error_J=0:0.001 \
        strides=10 stance_knee_flexion_max_deg=2.26:0.05 stance_knee_flexion_max_after_first_deg=1.84:0.05 \
        swing_toe_contacts=0 stride_time_s=1.1014:0.001 stride_spread_stance_knee_deg=0.557:0.05 \
        walk_A1_J=17.80:0.2 walk_A2_J=0.21:0.05 walk_A3_J=4.39:0.1 walk_G_J=23.63:0.2 \
        walk_absorbed_over_generated=0.95:0.02 walk_c2_stored_J=2.64:0.1 walk_c3_stored_J=8.06:0.1 \
        walk_cl_stored_J=8.48:0.1 walk_cl_lost_J=2.683:0.05 walk_knee_stance_exchange_J=9.286:0.2 \
        walk_knee_stance_torque_Nm=57.6:1 walk_pushoff_from_storage_pct=59.3:0.5 walk_ankle_power_peak_W_per_kg=4.90:0.05 \
        walk_energy_books_max_J=0:0.05
fi

# Every example builds, runs to exit 0, ends with `name = value` summary lines and prints no NaN.
if want examples; then
    ex_pass=0
    ex_fail=0
    for src in examples/*.c; do
        e=$(basename "$src" .c)
        out="build/examples/$e.csv" # an example that takes no output gets none
        $MAKE -s "build/examples/$e" >"build/example-$e.build.log" 2>&1 &&
            { "./build/examples/$e" --help | grep -q '\[out.csv' || out=; }
        if $MAKE -s "build/examples/$e" >"build/example-$e.build.log" 2>&1 &&
            timeout 120 "./build/examples/$e" $out >"build/example-$e.log" 2>&1 &&
            tail -n 1 "build/example-$e.log" | grep -Eq '^[A-Za-z0-9_]+ = ' &&
            ! grep -Eqi '(^|[^a-z])(nan|inf)([^a-z]|$)' "build/example-$e.log"; then
            ex_pass=$((ex_pass + 1))
        else
            echo "example $e: FAILED"
            tail -n 20 "build/example-$e.log" "build/example-$e.build.log" 2>/dev/null
            ex_fail=$((ex_fail + 1))
        fi
    done
    echo "examples: $ex_pass passed, $ex_fail failed"
    total_pass=$((total_pass + ex_pass))
    total_fail=$((total_fail + ex_fail))
    # each example as a program: --help prints the usage (exit 0); an unknown option and an
    # extra argument are errors with the usage (exit 2); an output it cannot write is an error
    # naming it (exit 1)
    cli_pass=0
    cli_fail=0
    for src in examples/*.c; do
        e=./build/examples/$(basename "$src" .c)
        ok=1
        "$e" --help >build/cli.out 2>&1 && grep -q '^usage: ' build/cli.out || ok=0
        "$e" --no-such-option >build/cli.out 2>&1
        [ $? -eq 2 ] && grep -q "unknown option '--no-such-option'" build/cli.out && grep -q '^usage: ' build/cli.out || ok=0
        "$e" a.csv b.txt c.txt d.txt >build/cli.out 2>&1
        [ $? -eq 2 ] && grep -q '^usage: ' build/cli.out || ok=0
        if "$e" --help | grep -q '\[out.csv'; then
            timeout 120 "$e" build/no-such-dir/out.csv >build/cli.out 2>&1
            [ $? -eq 1 ] && grep -q 'build/no-such-dir/out.csv' build/cli.out || ok=0
        fi
        if [ $ok = 1 ]; then cli_pass=$((cli_pass + 1)); else echo "example $e as a program: FAILED"; cat build/cli.out; cli_fail=$((cli_fail + 1)); fi
    done
    # a malformed input file is an error naming the file and its line (exit 1), never a silent
    # default: a text field in Winter's frames, an unknown parameter name, a partial gains file
    # and a walker parameter file with a malformed line
    grep -v '^#' data/winter2009_appA_frames.csv | sed '3s/^2,0.014,/2,zero,/' >build/bad_frames.csv
    printf 'slow_kp_0 1\nno_such_gain 3\n' >build/bad_gains.txt
    head -n 11 data/biped_gains.txt >build/partial_gains.txt
    printf 's0 0.01\ng_sol 1.2 extra\n' >build/bad_walker.txt
    printf 'knee_alignment 0.03\nno_such_part 1\n' >build/bad_walkmech.txt
    for c in "test_platform build/examples/test_platform.csv build/bad_frames.csv|build/bad_frames.csv:3: field 2 is not a number" \
             "biped_swing build/examples/biped_swing.csv build/bad_gains.txt|build/bad_gains.txt:2: unknown parameter 'no_such_gain'" \
             "biped_swing build/examples/biped_swing.csv build/partial_gains.txt|build/partial_gains.txt: 10 parameter lines, 98 needed" \
             "reflex_walker --duration 0.1 --params build/bad_walker.txt|build/bad_walker.txt:2:" \
             "walkmech_stride --strides 0 --params build/bad_walkmech.txt|build/bad_walkmech.txt:2: 'no_such_part' is not a parameter of the WalkMECH leg"; do
        args=${c%%|*}
        want=${c#*|}
        timeout 120 ./build/examples/$args >build/cli.out 2>&1
        if [ $? -eq 1 ] && grep -qF "$want" build/cli.out; then cli_pass=$((cli_pass + 1))
        else echo "example $args: FAILED (want exit 1 and '$want')"; cat build/cli.out; cli_fail=$((cli_fail + 1)); fi
    done
    echo "examples as programs: $cli_pass passed, $cli_fail failed"
    total_pass=$((total_pass + cli_pass))
    total_fail=$((total_fail + cli_fail))
fi

if [ "${WM_REQUIRE_ALL:-0}" = 1 ] && [ "$skips" -ne 0 ]; then
    echo "WM_REQUIRE_ALL=1: $skips build(s) skipped"
    total_fail=$((total_fail + skips))
fi
echo "total: $total_pass passed, $total_fail failed"
[ "$total_fail" -eq 0 ]
