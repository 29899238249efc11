# A reflex walker run (bodies.h wm_walker_*; wcsv, its stride file wstride and wname set by the
# caller): a stride as a stick figure
# (every 40 ms from the 10th second), the right leg's joints and ground force averaged over its
# strides against Winter 1991's natural cadence, and the right leg's stimulations over the
# stride (the counterparts of Geyer & Herr 2010 Figs 5-6 and Timmers Figs 5, F-5, F-7)
set terminal pngcairo size 1300,1000 noenhanced font ",9"
set multiplot layout 3, 2 title wname
set title "one stride from t = 10 s, every 40 ms (right leg purple, left red)"
set xlabel "x (m)"; set ylabel "z (m)"
set size ratio -1
unset key
stick(leg) = sprintf("< awk -F, 'NR > 1 && $1 >= 10 && $1 < 11.2 && (NR %% 8) == 0 { if (%d == 0) printf \"%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n\\n\", $29, $30, $2, $3, $31, $32, $33, $34, $35, $36, $37, $38, $33, $34; else printf \"%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n%%s,%%s\\n\\n\", $2, $3, $39, $40, $41, $42, $43, $44, $45, $46, $41, $42 }' ".wcsv, leg)
plot stick(0) using 1:2 with lines lw 1 lc 1, stick(1) using 1:2 with lines lw 1 lc 7
set size noratio
set key top right
w91 = "data/winter1991_natural_2pct.csv"
rs = wstride
set xlabel "% stride (right heel strike to heel strike)"
# the walker's hip angle is the thigh against its trunk, which leans forward; Winter's is the
# thigh against a nearly upright pelvis: the dashed curve takes the mean lean off
stats wcsv using (($1 >= 2) ? $4 : 1/0) nooutput name "LEAN"
set title sprintf("hip flexion (thigh against the trunk; the trunk leans %.1f deg forward on average)", LEAN_mean); set ylabel "deg"
plot w91 using 1:2 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991, natural", rs using 1:2 with lines lw 2 lc 1 title "walker, right", \
     rs using 1:($2 - LEAN_mean) with lines lw 1.5 dt 2 lc 1 title "walker, right, less the mean lean"
set title "knee flexion"
plot w91 using 1:4 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991, natural", rs using 1:3 with lines lw 2 lc 1 title "walker, right"
set title "ankle dorsiflexion"
plot w91 using 1:6 with points pt 7 ps 0.6 lc rgb "black" title "Winter 1991, natural", rs using 1:4 with lines lw 2 lc 1 title "walker, right"
set title "ground force on the right foot"; set ylabel "N/kg"
plot w91 using 1:20 with points pt 7 ps 0.6 lc rgb "black" title "Winter, vertical", rs using 1:6 with lines lw 2 lc 1 title "walker, vertical", \
     w91 using 1:22 with points pt 6 ps 0.6 lc rgb "gray40" title "Winter, forward", rs using 1:5 with lines lw 2 lc 2 title "walker, forward"
set title "right leg's stimulations"; set ylabel "stimulation"
set yrange [0:1.05]
plot for [m = 8:14] rs using 1:m with lines lw 2 lc (m - 7) title columnheader(m)
set autoscale y
unset multiplot
set key top left
set terminal pngcairo size 900,560 noenhanced font ",10"

