# PCM (clamp 0.35) against the exact void fraction at S_c/d_p 2.38: pressure at 45 mm and psi_m.
set datafile separator ','
set terminal pngcairo size 1100,760 font 'DejaVu Sans,11'
set output 'reference_0.9_pcm.png'
set multiplot layout 2,1 title 'Reference bed, 0.9 m/s, 26x2x140 cells (S_c/d_p 2.38): PCM with the seed''s clamp 0.35 against the exact method'
set xlabel 'time (s)'
set xrange [0:TMAX]
set ylabel 'pressure at 45 mm (Pa)'
set key top right
plot 'reference_0.9_exact_series.csv' every ::1 using 1:4 with lines lw 1.5 lc rgb '#1f5fbf' title 'exact', \
     'reference_0.9_pcm_series.csv' every ::1 using 1:4 with lines lw 1.5 lc rgb '#d7301f' title 'PCM, clamp 0.35'
set ylabel 'psi_m (normalised net mass flow)'
set logscale y
set key bottom right opaque box
set format y '10^{%L}'
plot 'reference_0.9_exact_series.csv' every ::1 using 1:($6 > 1e-14 ? $6 : 1e-14) with lines lw 1.5 lc rgb '#1f5fbf' title 'exact', \
     'reference_0.9_pcm_series.csv' every ::1 using 1:($6 > 1e-14 ? $6 : 1e-14) with lines lw 1.5 lc rgb '#d7301f' title 'PCM, clamp 0.35'
unset multiplot
