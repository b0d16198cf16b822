# The 10 s reference bed at 0.9 m/s with PCM (clamp 0.35) against the exact void fraction, both at
# S_c/d_p 2.38 (seed Figs. 2-3 and Table 3). Usage (from this folder): gnuplot pcm_10s.gp
# Reads reference_0.9_pcm_10s_series.csv and reference_0.9_exact_10s_series.csv (cfddem series, 5 ms rows).
set datafile separator ','
set terminal pngcairo size 1100,1100 font 'DejaVu Sans,11'
set output 'reference_0.9_pcm_10s.png'
PCM = 'reference_0.9_pcm_10s_series.csv'
EXACT = 'reference_0.9_exact_10s_series.csv'
set multiplot layout 3,1 title 'Reference bed, 0.9 m/s, 26x2x140 cells (S_c/d_p 2.38), 10 s: PCM with the seed''s clamp 0.35 against the exact method; statistics 5-10 s'
set xlabel 'time (s)'
set xrange [0:10]
set object 1 rect from 5,graph 0 to 10,graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid noborder
set ylabel 'pressure at 45 mm (Pa)'
set key top right opaque box
plot PCM every ::1 using 1:4 with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT every ::1 using 1:4 with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
set ylabel 'largest cell pressure (Pa)'
plot PCM every ::1 using 1:12 with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT every ::1 using 1:12 with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
set ylabel 'psi_m (normalised net mass flow)'
set logscale y
set format y '10^{%L}'
set key bottom right opaque box
plot PCM every ::1 using 1:($7 > 1e-14 ? $7 : 1e-14) with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT every ::1 using 1:($7 > 1e-14 ? $7 : 1e-14) with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
unset multiplot
