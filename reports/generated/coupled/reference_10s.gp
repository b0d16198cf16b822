# The 10 s reference bed at 0.9 m/s (exact void fraction) against the digitised experiment of
# van Wachem et al. (2001). Usage (from this folder):
#   gnuplot -e "MEAN=<mean p45 over 5-10 s>" reference_10s.gp
# Reads reference_0.9_exact_10s_series.csv (cfddem series, 5 ms rows), reference_0.9_exact_10s_psd.csv
# (analyze_reference.py) and ../../../validation-data/vanwachem2001/.
set datafile separator ','
set terminal pngcairo size 1100,1100 font 'DejaVu Sans,11'
set output 'reference_0.9_exact_10s.png'
EXP = '../../../validation-data/vanwachem2001/'
set multiplot layout 3,1 title 'Reference bed, 0.9 m/s, exact void fraction, 26x2x140 cells (S_c/d_p 2.38), 10 s; statistics 5-10 s'
set xlabel 'time (s); experiment traces shifted to start at 5 s'
set xrange [0:10]
set ylabel 'p(45 mm) - mean (Pa)'
set key top left opaque box
set object 1 rect from 5,graph 0 to 10,graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid noborder
plot 'reference_0.9_exact_10s_series.csv' every ::1 using 1:($4-MEAN) with lines lw 1.2 lc rgb '#1f5fbf' title 'cfddem (minus its 5-10 s mean)', \
     EXP.'relative_pressure.csv' every ::1 using ($1+2.0):2 with linespoints pt 7 ps 0.4 lw 1 lc rgb 'black' title 'experiment (its 3-6 s)'
set ylabel 'bed height (mm)'
plot 'reference_0.9_exact_10s_series.csv' every ::1 using 1:($13*1000) with lines lw 1.2 lc rgb '#2ca25f' title 'cfddem: 95 % of centres + r', \
     EXP.'height.csv' every ::1 using ($1+3.0):($2*1000) with linespoints pt 7 ps 0.4 lc rgb 'black' title 'experiment (its 2-4 s)'
unset object 1
set xlabel 'frequency (Hz)'
set xrange [0:10]
set ylabel 'PSD of p(45 mm), each / its peak'
set key top right
plot 'reference_0.9_exact_10s_psd.csv' every ::1 using 1:2 with linespoints pt 7 ps 0.6 lw 1.5 lc rgb '#1f5fbf' title 'cfddem, Welch (3 Hann segments of 2.5 s)', \
     'reference_0.9_exact_10s_psd.csv' every ::1 using 3:4 with linespoints pt 5 ps 0.6 lw 1 lc rgb 'black' title 'experiment trace, Welch (3 segments of 1.5 s)', \
     EXP.'psd.csv' every ::1 using 1:($2/2323800.0) with lines dt 2 lw 1.5 lc rgb 'black' title 'experiment, published PSD (/ its peak)'
unset multiplot
