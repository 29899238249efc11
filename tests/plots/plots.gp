# plots.gp - figures of the examples' CSV output (make plots). Run from the repository's top
# folder after `make examples` has written build/examples/*.csv.
set datafile separator ","
set terminal pngcairo size 900,560 noenhanced font ",10"
set grid
set key top left

set output "build/plots/test_platform.png"
# Haider Figs 15-24: the joint angles over the stride, the knee's spring torque, and the hip-knee
# (here thigh-knee) cyclogram
set terminal pngcairo size 1300,520 noenhanced font ",10"
set multiplot layout 1, 3 title "Test platform (Haider Figs 15-24): the last simulated stride against Winter 2009, App. A"
set title "thigh and knee"
set xlabel "time in stride (s)"; set ylabel "angle (deg)"
plot "build/examples/test_platform.csv" using 1:3 with lines lw 2 lc 1 title "knee (simulated)", \
     "" using 1:2 with lines lw 2 lc 2 title "thigh (prescribed)", \
     "build/examples/test_platform_winter.csv" using 1:4 with points pt 7 ps 0.8 lc 1 \
     title "knee (Winter 2009)", \
     "" using 1:3 with points pt 7 ps 0.8 lc 2 title "thigh (Winter 2009)"
set title "knee spring torque"
set xlabel "time in stride (s)"; set ylabel "knee torque, flexion sense (N m)"
# the extension stop's impact before heel strike is a spike far above the swing's torques: the
# axis shows the swing, the spike's peak is written beside it
stats "build/examples/test_platform.csv" using 5 nooutput
set yrange [-15:25]
set label 1 sprintf("extension stop at 0.97 s:\npeak %.0f N m (off the axis)", STATS_max) at graph 0.45, graph 0.86
plot "build/examples/test_platform.csv" using 1:5 with lines lw 2 lc 3 title "simulated"
unset label 1
set autoscale y
set title "cyclogram"
set xlabel "thigh angle (deg)"; set ylabel "knee flexion (deg)"
plot "build/examples/test_platform.csv" using 2:3 with lines lw 2 lc 1 title "simulated", \
     "build/examples/test_platform_winter.csv" using 3:4 with linespoints pt 7 ps 0.6 lc 2 \
     title "Winter 2009"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/test_platform_actuated.png"
# the platform as built (Haider sec 5, FORCE condition): the servo-driven thigh and hip against
# Winter, the knee, and the motors' currents
set terminal pngcairo size 1100,800 noenhanced font ",10"
set multiplot layout 2, 2 title "Test platform as built (Haider sec 5, FORCE): RE 40 motors, 1:160 gearhead, 5 mm ballscrew"
act = "build/examples/test_platform_actuated.csv"
w09 = "build/examples/test_platform_winter.csv"
set title "thigh"
set xlabel "time in stride (s)"; set ylabel "thigh angle (deg)"
plot act using 1:2 with lines lw 2 lc 1 title "servo-driven", \
     w09 using 1:3 with points pt 7 ps 0.8 lc 2 title "Winter 2009, App. A"
set title "hip height"
set ylabel "hip height (m)"
plot act using 1:4 with lines lw 2 lc 1 title "ballscrew carriage", \
     w09 using 1:5 with points pt 7 ps 0.8 lc 2 title "Winter 2009 (greater trochanter)"
set title "knee"
set ylabel "knee flexion (deg)"
plot act using 1:6 with lines lw 2 lc 3 title "passive spring knee", \
     w09 using 1:4 with points pt 7 ps 0.8 lc 2 title "Winter 2009"
set title "motor currents"
set ylabel "current (A)"
set offsets 0, 0, graph 0.1, graph 0.1 # the peaks inside the frame
# the drives' current limits (test_platform.c: 30 A thigh, 10 A hip), dashed
set arrow 1 from graph 0, first 30 to graph 1, first 30 nohead dt 2 lc 4
set arrow 2 from graph 0, first -30 to graph 1, first -30 nohead dt 2 lc 4
set arrow 3 from graph 0, first 10 to graph 1, first 10 nohead dt 2 lc 6
set arrow 4 from graph 0, first -10 to graph 1, first -10 nohead dt 2 lc 6
set yrange [-35:35]
plot act using 1:7 with lines lw 2 lc 4 title "thigh motor (limit 30 A, dashed)", \
     act using 1:8 with lines lw 2 lc 6 title "hip (ballscrew) motor (limit 10 A)"
unset arrow 1; unset arrow 2; unset arrow 3; unset arrow 4
set autoscale y
set offsets 0, 0, 0, 0
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/test_platform_keyframed.png"
# the paper's own thigh motion (its keyframes, read from its text: a 1.04 s stride, -15..20 deg,
# the swing move placed by its 170 deg/s peak at 70 %) against Winter's, and what the platform
# (FORCE) makes of it: Haider Figs 15-16 and Table 3's counterpart, on the % of the stride
set terminal pngcairo size 1200,480 noenhanced font ",10"
set multiplot layout 1, 2 title "Test platform on the paper's keyframed thigh (1.04 s stride) against Winter 2009 (0.987 s), FORCE"
kf = "build/examples/test_platform_keyframed.csv"
set title "thigh (Haider Fig 15)"
set xlabel "% stride"; set ylabel "thigh angle (deg)"
plot kf using 1:2 with points pt 7 ps 0.7 lc rgb "black" title "Winter 2009", \
     kf using 1:4 with lines lw 4 lc 1 title "platform thigh (servo-driven)", \
     kf using 1:3 with lines lw 2 dt 2 lc 2 title "keyframes (smoothstep moves; the thigh on them)"
set title "knee (Haider Fig 16)"
set ylabel "knee flexion (deg)"
plot kf using 1:5 with points pt 7 ps 0.7 lc rgb "black" title "Winter 2009", \
     kf using 1:6 with lines lw 2 lc 3 title "platform knee (8 kN/m spring)"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/atknee_swing.png"
set title "All-Terrain knee swing (Toronto MHSc) against Winter"
set xlabel "% stride"; set ylabel "knee flexion (deg)"
set key top right
cadences = "slow natural fast"
plot for [i = 1:3] "build/examples/atknee_swing.csv" \
     using (strcol(1) eq word(cadences, i) ? $2 : NaN):4 with lines lw 2 lc i title word(cadences, i)." (sim)", \
     for [i = 1:3] "" using (strcol(1) eq word(cadences, i) ? $2 : NaN):5 with points pt 7 ps 0.8 lc i \
     title word(cadences, i)." (Winter 1991)"

set key top left
set output "build/plots/cmg_shank.png"
# one quantity per panel, each with its unit
set multiplot layout 3, 1 title "CMG in the shank (Timmers Fig 6 quantities): trip at 1.0 s"
set title ""; set xlabel ""
set ylabel "gimbal angle (deg)"
plot "build/examples/cmg_shank.csv" using 1:3 with lines lw 2 lc 1 title "gamma"
set ylabel "torque (N m)"
plot "build/examples/cmg_shank.csv" using 1:5 with lines lw 2 lc 2 title "tau_GM (gimbal motor)", \
     "" using 1:6 with lines lw 2 lc 3 title "tau_AP (on the shank)"
set xlabel "t (s)"; set ylabel "|dH| (N m s)"
plot "build/examples/cmg_shank.csv" using 1:8 with lines lw 2 lc 4 title "exchanged angular momentum"
unset multiplot

set output "build/plots/walkmech_stride.png"
# Unal Fig 10: a panel per joint, each against Winter 1991's natural cadence (points, its own 2 %
# grid: data/winter1991_natural_2pct.csv)
# the rows of one stride, in order: the last row (the next heel strike, pct_stride wrapped to 0)
# would draw a line back to the start
stride = "< awk -F, 'NR == 1 || $2 + 0 >= p { print; p = $2 + 0 }' build/examples/walkmech_stride.csv"
w91n = "data/winter1991_natural_2pct.csv"
set terminal pngcairo size 1300,460 noenhanced font ",10"
set multiplot layout 1, 3 title "WalkMECH stride (Unal Fig 10): the prosthesis's joints against Winter 1991 (natural cadence)"
set key top left
set xlabel "% stride"; set ylabel "angle (deg)"
set title "hip flexion"
plot w91n using 1:2 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", stride using 2:3 with lines lw 2 lc 1 title "WalkMECH"
set title "knee flexion"
plot w91n using 1:4 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", stride using 2:4 with lines lw 2 lc 2 title "WalkMECH"
set title "ankle dorsiflexion"
plot w91n using 1:6 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", stride using 2:5 with lines lw 2 lc 3 title "WalkMECH"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/walkmech_kinetics.png"
# Unal Figs 11-12: the prosthesis's joint torques and powers; then the energy its springs store
set terminal pngcairo size 900,820 noenhanced font ",10"
set multiplot layout 3, 1 title "WalkMECH stride (Unal Figs 11-12): torques, powers, stored energy"
set title ""; set xlabel ""
set ylabel "torque (N m)"
plot stride using 2:9 with lines lw 2 lc 2 title "knee", "" using 2:10 with lines lw 2 lc 3 title "ankle"
set ylabel "power (W)"
plot stride using 2:11 with lines lw 2 lc 2 title "knee", "" using 2:12 with lines lw 2 lc 3 title "ankle"
set xlabel "% stride"; set ylabel "stored energy (J)"
plot stride using 2:13 with lines lw 2 lc 4 title "C2", "" using 2:14 with lines lw 2 lc 5 title "C3", \
     "" using 2:15 with lines lw 2 lc 6 title "CL"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/walkmech_walk.png"
# the walk of many strides on Winter's hip motion (walkmech_stride's out_walk.csv): the joints,
# the ground under heel and toe (no toe in swing), the energy the three elements hold
walk = "build/examples/walkmech_stride_walk.csv"
set terminal pngcairo size 1100,820 noenhanced font ",10"
set multiplot layout 3, 1 title "WalkMECH on Winter's hip motion: ten strides, the sound leg regulating the hip"
set title ""; set xlabel ""; set key top right
set ylabel "angle (deg)"
plot walk using 1:6 with lines lw 2 lc 2 title "knee flexion", "" using 1:7 with lines lw 2 lc 3 title "ankle dorsiflexion"
set ylabel "ground force (N)"
plot walk using 1:9 with lines lw 2 lc 1 title "heel", "" using 1:10 with lines lw 2 lc 7 title "toe"
set xlabel "t (s)"; set ylabel "stored energy (J)"
plot walk using 1:15 with lines lw 2 lc 4 title "C2", "" using 1:16 with lines lw 2 lc 5 title "C3", \
     "" using 1:17 with lines lw 2 lc 6 title "CL"
unset multiplot

set output "build/plots/walkmech_energy_flow.png"
# Unal Fig 12: the knee's and the ankle's power over a steady stride of the walk (its 5th, from
# its heel strike) against Winter 1991's natural cadence (W/kg; our 75 kg)
steady = "< awk -F, 'NR == 1 || $2 == 5' build/examples/walkmech_stride_walk.csv"
set terminal pngcairo size 1100,460 noenhanced font ",10"
set multiplot layout 1, 2 title "WalkMECH power flow (Unal Fig 12): a steady stride of the walk against Winter 1991"
set key top left; set xlabel "% stride (from heel strike)"; set ylabel "power (W/kg)"
set title "knee"
plot w91n using 1:16 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", steady using 3:($13 / 75.0) with lines lw 2 lc 2 title "WalkMECH"
set title "ankle"
plot w91n using 1:18 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", steady using 3:($14 / 75.0) with lines lw 2 lc 3 title "WalkMECH"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/muscle_curves.png"
# one x quantity per panel: the fibre's length curves, the tendon's strain curve, the velocity curve
set terminal pngcairo size 1300,460 noenhanced font ",10"
set multiplot layout 1, 3 title "Geyer muscle curves (Timmers Figs C-2..C-4)"
# the CSV interleaves the series row by row: each is drawn from its own rows
series(c) = sprintf("< awk -F, '$1 == \"%s\"' build/examples/muscle_curves.csv", c)
set title "fibre length: active f_l, parallel f_pe, buffer f_be"
set xlabel "l_CE / l_opt"; set ylabel "F / F_max"
plot series("f_l") using 2:3 with lines lw 2 lc 1 title "f_l", \
     series("f_pe") using 2:3 with lines lw 2 lc 2 title "f_pe", series("f_be") using 2:3 with lines lw 2 lc 3 title "f_be"
set title "series elastic element (tendon)"
set xlabel "tendon strain (l_SE - l_slack) / l_slack"
plot series("f_se") using 2:3 with lines lw 2 lc 4 title "f_se"
set title "force-velocity (shortening < 0)"
set xlabel "v_CE / v_max"
plot series("f_v") using 2:3 with lines lw 2 lc 6 title "f_v"
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/r3r60_bench.png"
# Timmers App. B-2: the release test (Fig B-3) and the stance-flexion test (Fig B-4)
set multiplot layout 1, 2 title "3R60 reduced knee on the bench (Timmers App. B-2)"
set key top right
set title "release from 60 deg (cf. Fig B-3): the first 0.2 s"
set xlabel "t (s)"; set ylabel "knee flexion (deg)"
rel(c) = sprintf("< awk -F, '$1 == \"%s\"' build/examples/r3r60_bench.csv", c)
set xrange [0:0.2]
set yrange [-10:65]
plot rel("release_printed") using 2:3 with lines lw 2 lc 1 title "as printed (diverges at 0.03 s)", \
     rel("release_clamped") using 2:3 with lines lw 2 lc 2 title "passivity clamp"
set autoscale x; set autoscale y
set title "stance flexion under 700 N (cf. Fig B-4)"
set ylabel "stance flexion (deg)"
plot rel("stance") using 2:3 with lines lw 2 lc 3 title "RK4, 10 us"
unset multiplot
set key top left

set output "build/plots/biped_swing.png"
# Toronto MHSc Figs 7-1 and 7-3's counterpart: the right knee over the swing (toe-off to heel
# contact) on the thesis's Table 6-1 biped, every joint driven, then the All-Terrain knee as it
# comes, tuned for the cadence (in the thesis's 8-14 kN/m and free), at one setting for all
# three, and with the hips driven, against the reference (Winter 1991)
set terminal pngcairo size 1300,460 noenhanced font ",10"
set multiplot layout 1, 3 title "Biped swing on the thesis's Table 6-1 biped (Toronto MHSc Figs 7-1, 7-3 counterpart): right knee, Winter 1991 references; paired with the thesis's 1, 1.5, 2 m/s by cadence"
bs(c) = sprintf("< awk -F, '$1 == \"%s\"' build/examples/biped_swing.csv", c)
set key bottom left
do for [i = 1:3] {
    cad = word("slow natural fast", i)
    set title cad." cadence (".word("87 105 123", i)." steps/min; thesis ".word("1 1.5 2", i)." m/s, ".word("84.3 106.8 126.5", i)." steps/min)"
    set xlabel "time from toe-off (s)"; set ylabel "knee flexion (deg)"
    set offsets 0, 0, graph 0.05, graph 0.05 # a curve that ends at 0 deg stays in the frame
    plot bs(cad) using 2:3 with points pt 7 ps 0.7 lc rgb "black" title "Winter 1991", \
         "" using 2:4 with lines lw 2 lc 1 title "generator (all driven)", \
         "" using 2:5 with lines lw 2 lc 2 title "All-Terrain, 11 kN/m", \
         "" using 2:6 with lines lw 2 lc 3 title "All-Terrain, tuned in 8-14 kN/m", \
         "" using 2:7 with lines lw 2 dt 3 lc 7 title "All-Terrain, tuned free", \
         "" using 2:8 with lines lw 2 dt 2 lc 4 title "All-Terrain, one setting", \
         "" using 2:9 with lines lw 2 lc 6 title "11 kN/m, hips driven (Table 7-2)"
}
set offsets 0, 0, 0, 0
unset multiplot
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/biped_joints.png"
# every joint against its reference with all seven generators driven (Toronto MHSc Fig 6-3's
# counterpart), a row per cadence; and the natural swing as a stick figure every 40 ms, large
# enough to read. One key for all nine panels: it is said in the title.
set terminal pngcairo size 1300,1500 noenhanced font ",10"
set multiplot title "Biped, all generators driven by CMA-ES gains: joints against Winter 1991 (rows: slow, natural, fast)\nlines: the biped (purple right, green left); points: Winter 1991 (black right, gray left)"
bj(c, g) = sprintf("< awk -F, '$1 == \"%s\" && $3 == %d' build/examples/biped_swing_joints.csv", c, g)
jn = "hip knee ankle"
unset key
set size 0.333, 0.19
do for [i = 1:3] {
    cad = word("slow natural fast", i)
    do for [j = 1:3] {
        set origin (j - 1) * 0.333, 0.75 - (i - 1) * 0.19
        set title cad.": ".word(jn, j)." (deg)"
        set xlabel "time from toe-off (s)"; set ylabel "deg"
        plot bj(cad, j - 1) using 2:4 with points pt 7 ps 0.5 lc rgb "black", \
             "" using 2:5 with lines lw 2 lc 1, \
             bj(cad, j + 2) using 2:4 with points pt 6 ps 0.5 lc rgb "gray40", \
             "" using 2:5 with lines lw 2 lc 2
    }
}
set origin 0.2, 0.0
set size 0.6, 0.37
set title "natural cadence: the swing every 40 ms (right leg purple, left leg and HAT red)"
set xlabel "x (m)"; set ylabel "z (m)"
set size ratio -1
plot "< awk -F, 'NF == 0 || $2 == 0' build/examples/biped_swing_stick.csv" using 3:4 with lines lw 1.5 lc 1, \
     "< awk -F, 'NF == 0 || $2 == 1' build/examples/biped_swing_stick.csv" using 3:4 with lines lw 1.5 lc 7
set size noratio
set origin 0, 0
set size 1, 1
unset multiplot
set key top left
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/reflex_walker.png"
wcsv = "build/examples/reflex_walker.csv"; wstride = "build/examples/reflex_walker_stride.csv"
wname = "Reflex walker, the shipped set (data/walker_params.txt, Geyer's model on ROS2 at 0.2 ms, the gait-quality term): a stride, joints and ground force against Winter 1991, stimulations"
load "tests/plots/walker_run.gp"
set output "build/plots/reflex_walker_published.png"
wcsv = "build/examples/reflex_walker_published.csv"; wstride = "build/examples/reflex_walker_published_stride.csv"
wname = "Reflex walker, Geyer & Herr 2010's published set on Geyer's model (reflex_walker --published): a stride, joints and ground force against Winter 1991, stimulations"
load "tests/plots/walker_run.gp"
set output "build/plots/reflex_walker_walkmech.png"
wcsv = "build/examples/reflex_walker_walkmech.csv"; wstride = "build/examples/reflex_walker_walkmech_stride.csv"
wname = "Amputee walker with WalkMECH as its prosthetic leg (reflex_walker --walkmech, data/amputee_walkmech_params.txt): a stride, the prosthetic leg's joints and ground force against Winter 1991, stimulations"
load "tests/plots/walker_run.gp"
set output "build/plots/reflex_walker_amputee.png"
# The transfemoral amputee walker (bodies.h wm_walker_amputee: the 3R60 on the right
# knee, a passive foot, the residual hip's three muscles; data/amputee_params.txt): a stride as a
# stick figure, each leg's joints over its own stride against Winter 1991, the ground forces,
# and the residual hip's and the intact leg's stimulations (Timmers Figs 5(b), F-6, F-8)
set terminal pngcairo size 1300,1000 noenhanced font ",9"
set multiplot layout 3, 2 title "Transfemoral amputee walker (3R60, passive foot): a stride, both legs against Winter 1991, ground forces, stimulations"
set title "one stride from t = 10 s, every 40 ms (prosthetic leg purple, intact red)"
set xlabel "x (m)"; set ylabel "z (m)"
set size ratio -1
unset key
stick_amp(leg) = sprintf("< awk -F, 'NR > 1 && $1 >= 10 && $1 < 11.6 && (NR %% 8) == 0 { if (%d == 0) printf \"%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n\\n\", $29, $30, $2, $3, $31, $32, $33, $34, $35, $36, $37, $38, $33, $34; else printf \"%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n\\n\", $2, $3, $39, $40, $41, $42, $43, $44, $45, $46, $41, $42 }' build/examples/reflex_walker_amputee.csv", leg)
plot stick_amp(0) using 1:2 with lines lw 1 lc 1, stick_amp(1) using 1:2 with lines lw 1 lc 7
set size noratio
set key top right
ra = "build/examples/reflex_walker_amputee_stride.csv"
set xlabel "% stride (each leg's heel strike to heel strike)"
stats "build/examples/reflex_walker_amputee.csv" using (($1 >= 2) ? $4 : 1/0) nooutput name "LEAN"
set title sprintf("hip flexion (thigh against the trunk, which leans %.1f deg forward on average)", LEAN_mean); set ylabel "deg"
plot w91 using 1:2 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", ra using 1:2 with lines lw 2 lc 1 title "prosthetic", ra using 1:15 with lines lw 2 lc 7 title "intact"
set title "knee flexion"
plot w91 using 1:4 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", ra using 1:3 with lines lw 2 lc 1 title "prosthetic (3R60)", ra using 1:16 with lines lw 2 lc 7 title "intact"
set title "ankle dorsiflexion"
plot w91 using 1:6 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", ra using 1:4 with lines lw 2 lc 1 title "prosthetic (passive)", ra using 1:17 with lines lw 2 lc 7 title "intact"
set title "vertical ground force"; set ylabel "N/kg"
plot w91 using 1:20 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991", ra using 1:6 with lines lw 2 lc 1 title "prosthetic", ra using 1:19 with lines lw 2 lc 7 title "intact"
set title "stimulations: residual hip (solid), intact leg (dashed)"; set ylabel "stimulation"
set yrange [0:1.05]
plot ra using 1:12 with lines lw 2 lc 1 title "HAM, residual", ra using 1:13 with lines lw 2 lc 2 title "GLU, residual", ra using 1:14 with lines lw 2 lc 3 title "HFL, residual", \
     ra using 1:21 with lines lw 1.5 dt 2 lc 4 title "SOL, intact", ra using 1:24 with lines lw 1.5 dt 2 lc 5 title "VAS, intact", ra using 1:27 with lines lw 1.5 dt 2 lc 6 title "HFL, intact"
set autoscale y
unset multiplot
set key top left
set terminal pngcairo size 900,560 noenhanced font ",10"

set output "build/plots/reflex_walker_trip.png"
# The CMG case study (Timmers Fig 6(b), F-9): the amputee walker with the CMG in the prosthetic
# shank (data/amputee_cmg_params.txt) trips its intact leg on a box in late swing; the trip
# detector on the intact shank hands the gimbal to the fall controller for 0.5 s
# (reflex_walker --cmg --trip 7 build/examples/reflex_walker_trip.csv)
tr = "build/examples/reflex_walker_trip.csv"
stats tr using (($16 > 0) ? $1 : 1/0) nooutput name "COL"
stats tr using (($9 == 2) ? $1 : 1/0) nooutput name "ACT"
set terminal pngcairo size 1000,900 noenhanced font ",10"
set multiplot layout 4, 1 title sprintf("CMG in the prosthetic shank: a trip of the intact leg at %.3f s (line), the fall controller from %.3f s (dashed)", COL_min, ACT_min)
set xrange [COL_min - 0.4 : *]
set arrow 1 from COL_min, graph 0 to COL_min, graph 1 nohead lc rgb "black" lw 1.5
set arrow 2 from ACT_min, graph 0 to ACT_min, graph 1 nohead lc rgb "black" dt 2
set arrow 3 from ACT_max, graph 0 to ACT_max, graph 1 nohead lc rgb "black" dt 2
set title ""; set xlabel ""
set ylabel "gimbal angle (deg)"
plot tr using 1:5 with lines lw 2 lc 1 title "gamma"
set ylabel "torque (N m)"
# the gimbal motor chatters between its limits at every sample while the gimbal sits at its
# stop: drawn as its range over each 10 ms (band) and the mean over them (line)
bins(c) = sprintf("< awk -F, 'NR > 1 { b = int($1 / 0.01); if (b != cur) { if (n) print cur * 0.01 + 0.005 \",\" lo \",\" hi \",\" s / n; cur = b; n = 0; s = 0; lo = 1e30; hi = -1e30 } v = $%d; s += v; n++; if (v < lo) lo = v; if (v > hi) hi = v } END { if (n) print cur * 0.01 + 0.005 \",\" lo \",\" hi \",\" s / n }' %s", c, tr)
set offsets 0, 0, graph 0.05, graph 0.05
plot bins(7) using 1:2:3 with filledcurves fc rgb "#a0d8c0" fs transparent solid 0.6 title "tau_GM, range over 10 ms", \
     bins(7) using 1:4 with lines lw 2 lc 2 title "tau_GM (gimbal motor), mean over 10 ms", \
     tr using 1:8 with lines lw 2 lc 3 title "tau_AP (on the prosthetic shank)"
set offsets 0, 0, 0, 0
set ylabel "|dH| (N m s)"
plot tr using 1:15 with lines lw 2 lc 4 title "exchanged angular momentum since the detection"
set xlabel "t (s)"; set ylabel "force (N)"
plot tr using 1:10 with lines lw 2 lc 1 title "vertical GRF, prosthetic", tr using 1:11 with lines lw 2 lc 7 title "vertical GRF, intact", \
     tr using 1:16 with lines lw 2 lc 6 title "obstacle on the feet"
unset multiplot
unset arrow
set autoscale x
set terminal pngcairo size 900,560 noenhanced font ",10"
