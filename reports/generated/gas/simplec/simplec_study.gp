# SIMPLEC against SIMPLE from one bubbling state: relative difference of each statistic with the
# combined 95 % half-width (simplec_study.dat, from compare_arms.py's simplec_study.json).
set terminal pngcairo size 900,480 font ",11"
set output "simplec_study.png"
set title "SIMPLEC / SIMPLE - 1 per statistic, paired from one bubbling state (95 % combined intervals)"
set ylabel "relative difference"
set xtics ("p5 mean" 0, "SD p45" 1, "f p45" 2, "bed h" 3, "p5 mean" 5, "SD p45" 6, "f p45" 7, "bed h" 8, "p5 mean" 10, "SD p45" 11, "f p45" 12, "bed h" 13) rotate by -30
set xrange [-1:14]
set grid ytics
set label 1 "exact 2.38, 1-3 s" at 1.5, graph 0.95 center
set label 2 "exact 4.6, 1.5-5 s" at 6.5, graph 0.95 center
set label 3 "PCM 4.6, 1-5 s" at 11.5, graph 0.95 center
set key off
plot 0 lc rgb "gray" dt 2, "simplec_study.dat" using 3:4:5 with yerrorbars pt 7 ps 1.2 lc rgb "#1f77b4"
