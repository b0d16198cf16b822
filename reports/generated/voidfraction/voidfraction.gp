# Draws voidfraction_speed_error.png from voidfraction.tsv (make_report.py). Data blocks:
# 0-3 pcm, exact, satellite, kernel on 1 thread; 4-7 the same on all threads.
# Columns: 2 S_c/d_p, 3 threads, 4 ns/particle, 5 mean abs error, 6 max abs error, 7 min eps.
set terminal pngcairo size 1200,500 font "DejaVu Sans,11"
set output "voidfraction_speed_error.png"
set termoption noenhanced
set multiplot layout 1,2 title "Void fraction methods on a random packing of the reference bed (17,560 spheres, d_p 1.545 mm)"
set logscale xy
set xrange [1.15:8.5]
set xtics ("1.29" 1.29, "1.63" 1.63, "2.38" 2.38, "3.82" 3.82, "7.41" 7.41)
set grid
set key top right
set xlabel "S_c / d_p"
set style line 1 lc rgb "#d62728" lw 2 pt 7
set style line 2 lc rgb "#1f77b4" lw 2 pt 13
set style line 3 lc rgb "#2ca02c" lw 2 pt 5
set style line 4 lc rgb "#9467bd" lw 2 pt 9
set arrow 1 from 3.82, graph 0 to 3.82, graph 1 nohead dt 2 lc rgb "gray40"
set arrow 2 from 1.63, graph 0 to 1.63, graph 1 nohead dt 2 lc rgb "gray40"
set ylabel "mean |eps - eps exact| over the packed region"
plot "voidfraction.tsv" index 0 using 2:5 with linespoints ls 1 title "PCM", \
     "" index 2 using 2:5 with linespoints ls 3 title "satellite (29 pieces)", \
     "" index 3 using 2:5 with linespoints ls 4 title "kernel (support 1.5 d_p)"
set ylabel "ns per particle (median; solid 1 thread, dashed all threads)"
plot "voidfraction.tsv" index 0 using 2:4 with linespoints ls 1 title "PCM", \
     "" index 1 using 2:4 with linespoints ls 2 title "exact", \
     "" index 2 using 2:4 with linespoints ls 3 title "satellite", \
     "" index 3 using 2:4 with linespoints ls 4 title "kernel", \
     "" index 4 using 2:4 with linespoints ls 1 dt 2 notitle, \
     "" index 5 using 2:4 with linespoints ls 2 dt 2 notitle, \
     "" index 6 using 2:4 with linespoints ls 3 dt 2 notitle, \
     "" index 7 using 2:4 with linespoints ls 4 dt 2 notitle
unset multiplot
