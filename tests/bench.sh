#!/bin/sh
# make bench: instructions per call (valgrind callgrind: the difference of two run lengths, so
# start-up cancels; repeatable) and the median of five timed runs per call, for the double and
# float builds of tests/bench.c, then the summary lines. Nothing is asserted: it measures.
set -eu
GCC=${GCC:-gcc}
d=build/bench
mkdir -p $d
# the peers, where their Debian packages are installed (skipped with a line that names it)
gsl_def= gsl_lib=
if [ -f /usr/include/gsl/gsl_odeiv2.h ]; then gsl_def=-DWM_BENCH_GSL; gsl_lib="-lgsl -lgslcblas"
else echo "SKIP GSL peer: libgsl-dev not installed (apt-get install libgsl-dev)"; fi
$GCC -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror $gsl_def tests/bench.c -o $d/bench_double $gsl_lib -lm
have_mj=0 have_mjb=0
if [ -f /usr/include/mujoco/mujoco.h ]; then
    $GCC -std=c99 -O2 -Wall -Wextra tests/peers/mujoco_leg2.c -o $d/bench_mujoco -lmujoco -lm && have_mj=1
    $GCC -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -I. tests/peers/mujoco_biped.c -o $d/bench_mujoco_biped \
        -lmujoco -lm && have_mjb=1
else echo "SKIP MuJoCo peers (swing leg, biped): libmujoco-dev not installed (apt-get install libmujoco-dev)"; fi
py=/usr/bin/python3
have_np=0; have_sp=0
if $py -c 'import numpy' 2>/dev/null; then have_np=1
else echo "SKIP numpy peer: python3-numpy not installed for $py (apt-get install python3-numpy)"; fi
if [ $have_np = 1 ] && $py -c 'import scipy.integrate' 2>/dev/null; then have_sp=1
else echo "SKIP scipy peer: python3-scipy not installed for $py (apt-get install python3-scipy)"; fi
$GCC -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -DWM_FLOAT -Wdouble-promotion -Wfloat-conversion \
    -Wconversion tests/bench.c -o $d/bench_float -lm
have_vg=1
command -v valgrind >/dev/null 2>&1 || { have_vg=0; echo "SKIP instructions: valgrind not found (apt-get install valgrind)"; }

# the float build has no GSL bench; a bench missing from a build gets "-"
has() { ./$d/bench_$1 list | grep -qx "$2"; }
count() { # $1 build, $2 bench, $3 n: instructions of the whole run
    valgrind --tool=callgrind --callgrind-out-file=$d/cg.out ./$d/bench_$1 "$2" "$3" >/dev/null 2>&1
    grep -m1 '^summary:' $d/cg.out | awk '{print $2}'
}
ns_per_call() { # $1 build, $2 bench, $3 n: median of five runs, ns per call
    for r in 1 2 3 4 5; do
        s=$(date +%s%N); ./$d/bench_$1 "$2" "$3"; e=$(date +%s%N)
        echo $(( (e - s) / $3 ))
    done | sort -n | sed -n 3p
}
printf '%-28s %14s %14s %12s %12s\n' bench "instr/call dbl" "instr/call flt" "ns/call dbl" "ns/call flt"
for b in $(./$d/bench_double list); do
    case $b in
        swing_*) n1=2; n2=4; nt=200 ;;
        walkmech_*|biped_*|platform_*|walker_*) n1=1000; n2=3000; nt=50000 ;;
        *) n1=1000; n2=3000; nt=2000000 ;;
    esac
    row="$b"
    for v in double float; do
        if [ $have_vg = 1 ] && has $v $b; then
            i1=$(count $v $b $n1); i2=$(count $v $b $n2)
            row="$row $(( (i2 - i1) / (n2 - n1) ))"
        else
            row="$row -"
        fi
    done
    for v in double float; do if has $v $b; then row="$row $(ns_per_call $v $b $nt)"; else row="$row -"; fi; done
    echo "$row" | awk '{printf "%-28s %14s %14s %12s %12s\n", $1, $2, $3, $4, $5}'
    echo "$row" >>$d/rows.txt
done

# The 2-segment swing leg (thigh prescribed, shank free, one simulated second, dt 5e-4 for the
# fixed-step schemes) beside its peers, in the same run: microseconds per simulated second,
# instructions per simulated second, and the largest difference of the final state (shank angle
# in rad, rate in rad/s) from the library's generic multibody. Times: seven rounds, each timing
# every compiled contender once in turn (so a neighbour's load falls on all of them alike), and
# the least of each one's seven (the others carry other tenants' load); the Python peers time
# themselves the same way. Instructions are repeatable; on a shared machine times are not.
ref=$(./$d/bench_double swing_leg2_multibody_1s 1 print | head -1)
maxdiff() { echo "$1" | awk -v ref="$ref" '{ split(ref, r, " "); a = $1 - r[1]; b = $2 - r[2];
    a = a < 0 ? -a : a; b = b < 0 ? -b : b; printf "%.1e", (a > b) ? a : b }'; }
peer_row() { printf '%-34s %12s %14s %16s\n' "$1" "$2" "$3" "$4"; echo "$1 $2 $3" >>$d/peers.txt; }
rm -f $d/peers.txt $d/times.txt
contenders=""
for b in swing_leg2_multibody_1s swing_leg2_generic_1s swing_leg2_handwritten_1s swing_leg2_gsl_rk4_1s; do
    has double $b && contenders="$contenders double:$b"
done
[ $have_mj = 1 ] && contenders="$contenders mujoco:swing_leg2_mujoco_1s"
for r in 1 2 3 4 5 6 7; do
    for c in $contenders; do
        s=$(date +%s%N); ./$d/bench_${c%%:*} ${c#*:} 20 >/dev/null; e=$(date +%s%N)
        echo "${c#*:} $(( (e - s) / 1000 / 20 ))" >>$d/times.txt
    done
done
least() { awk -v b="$1" '$1 == b { if (m == "" || $2 < m) m = $2 } END { print m }' $d/times.txt; }
instr() { # $1 build, $2 bench: instructions per simulated second
    if [ $have_vg = 1 ]; then echo $(( ($(count $1 $2 4) - $(count $1 $2 2)) / 2 )); else echo -; fi; }
printf '%-34s %12s %14s %16s\n' "swing leg, 1 simulated s" "us/sim-s" "instr/sim-s" "max |state diff|"
for c in $contenders; do
    v=${c%%:*}; b=${c#*:}
    name="library $b"; [ $v = mujoco ] && name=mujoco_2.2_rk4
    out=$(./$d/bench_$v $b 1 print | head -1)
    peer_row "$name" "$(least $b)" "$(instr $v $b)" "$(maxdiff "$out")"
done
for p in numpy scipy; do
    [ $p = numpy ] && [ $have_np = 0 ] && continue
    [ $p = scipy ] && [ $have_sp = 0 ] && continue
    out=$($py tests/peers/leg2.py $p 7)
    name=numpy_rk4; [ $p = scipy ] && name=scipy_solve_ivp_rk45
    peer_row "$name" "$(echo "$out" | awk '$1 == "us_per_simulated_s" { print $3 }')" - "$(maxdiff "$(echo "$out" | sed -n 2p)")"
done
rm -f $d/times.txt

# The seven-segment biped standing (biped_rk4_step's scenario: wm_biped_default set down from
# wm_biped_stand, PD generators kp 3000 kd 100, RK4 at 0.1 ms, contacts updated every 10 steps)
# beside MuJoCo 2.2's model of it with MuJoCo's own soft contact (tests/peers/mujoco_biped.c), at
# MuJoCo's default Euler at 2 ms and at RK4 at 0.1 ms, one simulated second per run from the
# stand. Time: CPU time per simulated second in the peer's process (clock(), the model build
# excluded), seven rounds each running MuJoCo at both steps and the library's loop
# (b_biped_step's, compiled into the peer; and the same on ROS2 at 2 ms) once in turn, the least
# of each. Instructions per
# simulated second: MuJoCo's by callgrind, the difference of 4 and 2 runs over 2 as for the swing
# leg (start-up and the model build cancel), the library's the biped_rk4_step row's per step
# times 10,000. Accuracy: 2 s of each against the library at RK4 10 us (the peer's `accuracy`
# mode prints those lines itself, in about 15 s).
rm -f $d/biped.txt
if [ $have_mjb = 1 ]; then
    ./$d/bench_mujoco_biped time 7 | awk '{ print "time", $1, $3 }' >>$d/biped.txt
    for b in biped_mujoco_euler_2ms biped_mujoco_rk4_100us biped_library_ros2_2ms; do echo "instr $b $(instr mujoco_biped $b)" >>$d/biped.txt; done
    ./$d/bench_mujoco_biped accuracy >>$d/biped.txt || echo "biped_mujoco_accuracy = - (the peer failed)" >>$d/biped.txt
fi
gsl_evals=$(./$d/bench_double swing_leg2_gsl_rk4_1s 1 print 2>/dev/null | awk '$1 == "gsl_rhs_calls_per_step" { print $3 }')
touch $d/biped.txt
cat $d/rows.txt $d/peers.txt $d/biped.txt | awk -v ge="${gsl_evals:-0}" '
    function ratio(a, b) { return (a > 0 && b > 0) ? sprintf("%.2f", a / b) : "-" }
    $1 == "muscle_derivative" { md = $2 }
    $1 == "walkmech_rk4_step" { ws = $4; wsi = $2 }
    $1 == "walkmech_ros2_step" { wr = $4; wri = $2 }
    $1 == "walkmech_ros2_jac_step" { wj = $4; wji = $2 }
    $1 == "walkmech_ros2_mech_step" { wm = $4; wmi = $2 }
    $1 == "biped_rk4_step" { bs = $4; bsi = $2 }
    $1 == "platform_rk4_step" { ps = $4; psi = $2 }
    $1 == "reflex_step" { rs = $4; rsi = $2; rsf = $3 }
    $1 == "walker_rk4_step" { ks = $4; ksi = $2 }
    $1 == "walker_ros2_step" { kr = $4; kri = $2 }
    $1 == "library" && $2 == "swing_leg2_multibody_1s" { mb = $3; mbi = $4 }
    $1 == "library" && $2 == "swing_leg2_generic_1s" { lg = $3; lgi = $4 }
    $1 == "library" && $2 == "swing_leg2_handwritten_1s" { hw = $3; hwi = $4 }
    $1 == "library" && $2 == "swing_leg2_gsl_rk4_1s" { gsl = $3; gsli = $4 }
    $1 == "mujoco_2.2_rk4" { mj = $2; mji = $3 }
    $1 == "numpy_rk4" { np = $2 }
    $1 == "scipy_solve_ivp_rk45" { sp = $2 }
    $1 == "time" { bt[$2] = $3 }
    $1 == "instr" { bi[$2] = $3 }
    $1 ~ /^biped_(accuracy|reference|standing|mujoco)_/ { bacc = bacc $0 "\n" }
    END {
        printf "leg2_multibody_us_per_simulated_s = %.0f us\n", mb
        printf "leg2_handwritten_us_per_simulated_s = %.0f us\n", hw
        printf "leg2_generic_vs_handwritten = %s (instructions; time: %s; through wm_leg_forward_dynamics: %s and %s)\n", ratio(mbi, hwi), ratio(mb, hw), ratio(lgi, hwi), ratio(lg, hw)
        if (mj) printf "leg2_speedup_vs_mujoco = %s (time; instructions: %s)\n", ratio(mj, mb), ratio(mji, mbi)
        else print "leg2_speedup_vs_mujoco = - (libmujoco-dev missing)"
        lt = bt["biped_library_rk4_100us"]; li = bsi * 10000
        if (lt) {
            printf "biped_speedup_vs_mujoco_euler_2ms = %s (time; instructions: %s; MuJoCo'"'"'s own soft contact, its default Euler at 2 ms, against the library'"'"'s RK4 at 0.1 ms)\n", ratio(bt["biped_mujoco_euler_2ms"], lt), ratio(bi["biped_mujoco_euler_2ms"], li)
            printf "biped_speedup_vs_mujoco_rk4_100us = %s (time; instructions: %s; both RK4 at 0.1 ms)\n", ratio(bt["biped_mujoco_rk4_100us"], lt), ratio(bi["biped_mujoco_rk4_100us"], li)
            printf "biped_ros2_speedup_vs_mujoco_euler_2ms = %s (time; instructions: %s; the library on ROS2 at 2 ms, its Jacobian by differences kept 8 steps, against MuJoCo'"'"'s Euler at the same step)\n", ratio(bt["biped_mujoco_euler_2ms"], bt["biped_library_ros2_2ms"]), ratio(bi["biped_mujoco_euler_2ms"], bi["biped_library_ros2_2ms"])
            printf "biped_peer_us_per_simulated_s = %d library RK4 0.1 ms, %d library ROS2 2 ms, %d MuJoCo Euler 2 ms, %d MuJoCo RK4 0.1 ms (CPU time, the least of 7 rounds, model build excluded)\n", lt, bt["biped_library_ros2_2ms"], bt["biped_mujoco_euler_2ms"], bt["biped_mujoco_rk4_100us"]
            printf "biped_peer_instructions_per_simulated_s = %.0f library RK4 0.1 ms, %s library ROS2 2 ms, %s MuJoCo Euler 2 ms, %s MuJoCo RK4 0.1 ms\n", li, bi["biped_library_ros2_2ms"], bi["biped_mujoco_euler_2ms"], bi["biped_mujoco_rk4_100us"]
            printf "%s", bacc
        } else print "biped_speedup_vs_mujoco_euler_2ms = - (libmujoco-dev missing)"
        if (np) printf "leg2_speedup_vs_numpy = %.0f\n", np / mb
        if (sp) printf "leg2_speedup_vs_scipy = %.0f\n", sp / mb
        if (gsl) printf "rk4_speedup_vs_gsl = %s (time; instructions: %s; GSL rk4 makes %s evaluations a step by step doubling, the library 4)\n", ratio(gsl, hw), ratio(gsli, hwi), ge
        else print "rk4_speedup_vs_gsl = - (libgsl-dev missing)"
        printf "muscle_derivative_instructions = %s\n", md
        printf "walkmech_rk4_step_ns = %d ns\n", ws
        printf "walkmech_rk4_step_realtime_factor = %.1f (RK4 at 20 us, guards and events not counted)\n", 1e9 / (50000 * ws)
        printf "walkmech_rk4_step_instructions = %s\n", wsi
        printf "walkmech_ros2_step_ns = %d ns\n", wr
        printf "walkmech_ros2_step_instructions = %s\n", wri
        printf "walkmech_ros2_step_realtime_factor = %.1f (ROS2 at 1 ms, Jacobian by differences, guards and events not counted)\n", 1e9 / (1000 * wr)
        printf "walkmech_ros2_jac_step_ns = %d ns\n", wj
        printf "walkmech_ros2_jac_step_instructions = %s\n", wji
        printf "walkmech_ros2_jac_step_realtime_factor = %.1f (ROS2 at 1 ms, the assembled Jacobian, guards and events not counted; goal 200)\n", 1e9 / (1000 * wj)
        printf "walkmech_ros2_mech_step_ns = %d ns\n", wm
        printf "walkmech_ros2_mech_step_instructions = %s\n", wmi
        printf "walkmech_ros2_mech_step_realtime_factor = %.1f (as above, the positions eliminated: a 10 x 10 factor in place of 15 x 15, wm_ros2_make_mechanical)\n", 1e9 / (1000 * wm)
        printf "biped_rk4_step_instructions = %s\n", bsi
        printf "biped_realtime_factor = %.1f (RK4 at 0.1 ms, standing on PD generators and ten contacts; goal 300)\n", 1e9 / (10000 * bs)
        printf "platform_rk4_step_instructions = %s\n", psi
        printf "platform_realtime_factor = %.1f (RK4 at 50 us, FORCE: servos, motors, transmissions)\n", 1e9 / (20000 * ps)
        printf "reflex_step_instructions = %s (double; float %s): one leg'"'"'s Geyer-Herr controller at 1 kHz, %d ns a sample here\n", rsi, rsf, rs
        printf "walker_rk4_step_instructions = %s (the reflex walker: biped, 14 muscles, both legs'"'"' reflexes every 50 steps)\n", ksi
        printf "walker_realtime_factor = %.1f (RK4 at 20 us, the step Geyer'"'"'s ground law needs; goal 300; Hyfydy publishes about 150 for its reflex gait models)\n", 1e9 / (50000 * ks)
        printf "walker_ros2_step_instructions = %s (ROS2 at 0.2 ms, wm_walker_t.ros2: the Jacobian by differences, kept 16 steps)\n", kri
        printf "walker_ros2_realtime_factor = %.1f (ROS2 at 0.2 ms; goal 300)\n", 1e9 / (5000 * kr)
    }'
rm -f $d/rows.txt $d/peers.txt $d/biped.txt

# Every example, whole (wall time of one run, output to /dev/null; it prints its simulated time as
# `simulated_s = X s`, all its runs included): real-time factor = simulated / wall.
make -s examples >/dev/null
printf '%-20s %12s %12s %16s\n' example simulated_s wall_s realtime_factor
for e in $(ls examples/*.c | sed 's|examples/||; s|\.c$||'); do
    s=$(date +%s%N)
    sim=$(./build/examples/$e 2>/dev/null | awk '$1 == "simulated_s" { print $3 }')
    w=$(( $(date +%s%N) - s ))
    echo "$e ${sim:-0} $w" | awk '{ rt = ($2 > 0) ? sprintf("%.1f", $2 / ($3 * 1e-9)) : "-";
        printf "%-20s %12.4f %12.3f %16s\n", $1, $2, $3 * 1e-9, rt
        if ($1 == "walkmech_stride") printf "walkmech_stride_realtime_factor = %s\n", rt }' >>$d/ex.txt
done
grep -v realtime_factor $d/ex.txt
grep realtime_factor $d/ex.txt
rm -f $d/ex.txt

# The WalkMECH stride beside SUNDIALS CVODE (BDF, dense), in one process: the same model,
# Jacobian, guards and mode updates, the library's error-controlled run's tolerances
# (tests/peers/cvode_stride.c; Debian's libsundials-dev)
if [ -f /usr/include/cvode/cvode.h ]; then
    $GCC -std=c99 -O2 -Wall -Wextra -I. -Iexamples tests/peers/cvode_stride.c -o $d/cvode_stride \
        -lsundials_cvode -lsundials_nvecserial -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm &&
        ./$d/cvode_stride 2>/dev/null
else echo "SKIP CVODE peer: libsundials-dev not installed (apt-get install libsundials-dev)"; fi

# Both legs' reflex controllers on the Cortex-M4F (float, -O2) under QEMU: instructions per
# sample by SysTick with -icount shift=0 (calibrated on a loop of 1,000,000 instructions), and
# the reflex code's flash (-Os, not inlined, --gc-sections: every wm_ symbol the program keeps).
if command -v arm-none-eabi-gcc >/dev/null 2>&1 && command -v qemu-system-arm >/dev/null 2>&1; then
    m4="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 --specs=rdimon.specs -nostartfiles -T tests/m4f/mps2_an386.ld"
    q="qemu-system-arm -M mps2-an386 -nographic -icount shift=0 -semihosting-config enable=on,target=native -kernel"
    arm-none-eabi-gcc -std=c99 -O2 $m4 tests/m4f/startup.c tests/size/calibrate_m4f.c -o $d/cal.elf &&
    arm-none-eabi-gcc -std=c99 -O2 -DWM_FLOAT $m4 tests/m4f/startup.c tests/size/reflex_m4f.c -lm -o $d/reflex.elf &&
    arm-none-eabi-gcc -std=c99 -Os -fno-inline -DWM_FLOAT -ffunction-sections -fdata-sections -Wl,--gc-sections \
        $m4 tests/m4f/startup.c tests/size/reflex_m4f.c -lm -o $d/reflex_os.elf && {
        cal=$(timeout 60 $q $d/cal.elf 2>/dev/null | awk '{ print $2 }')
        ticks=$(timeout 60 $q $d/reflex.elf 2>/dev/null | awk '{ print $2 }')
        flash=$(arm-none-eabi-nm -S $d/reflex_os.elf | awk '$4 ~ /^wm_/ { print $2 }' | while read h; do printf '%d\n' "0x$h"; done | awk '{ s += $1 } END { print s }')
        echo "$cal $ticks $flash" | awk '{ printf "reflex_m4f_instructions_both_legs = %.0f (a 1 kHz sample; goal 20,000)\n", $2 * 1e6 / $1 / 1000
            printf "reflex_m4f_flash_bytes = %d (wm_reflex_*, wm_delay_* and their helpers at -Os; goal 4096)\n", $3 }'
    }
else
    echo "SKIP reflex on Cortex-M4F: arm-none-eabi-gcc or qemu-system-arm missing"
fi
