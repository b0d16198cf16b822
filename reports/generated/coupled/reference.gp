# Reference bed at 0.9 m/s: pressure at 45 mm about its mean, cfddem (exact, and PCM when given) against
# the digitised experiment of van Wachem et al. (2001), shifted in time to overlap.
set datafile separator ','
set terminal pngcairo size 1100,760 font 'DejaVu Sans,11'
set output OUT
set multiplot layout 2,1 title TITLE
set xlabel 'time (s): cfddem from the start; experiment shifted (pressure trace from 3 s, height from 2 s)'
set xrange [0:2]
set ylabel 'p(45 mm) - mean (Pa)'
set key top right
set yrange [-400:400]
plot EXACT using 1:($4-MEAN_EXACT) every ::1 with lines lw 1.5 lc rgb '#1f5fbf' title 'cfddem, exact void fraction (minus its 1-2 s mean)', \
     EXP using ($1-3.0):2 every ::1 with linespoints pt 7 ps 0.5 lw 1 lc rgb 'black' title 'experiment (van Wachem et al. 2001, from 3 s)'
set ylabel 'bed height (mm)'
set yrange [*:*]
plot EXACT using 1:($12*1000) every ::1 with lines lw 1.5 lc rgb '#2ca25f' title 'cfddem: 95 % of centres + r', \
     HEIGHT using ($1-2.0):($2*1000) every ::1 with linespoints pt 7 ps 0.5 lc rgb 'black' title 'experiment (from 2 s)'
unset multiplot
