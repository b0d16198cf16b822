# PCM (clamp 0.35) against the exact void fraction at S_c/d_p 2.38 (seed Figs. 2-3): the pressure at
# 45 mm, the largest cell pressure and psi_m over time. Columns are read by name, so series of any
# cfddem version serve. Usage (from this folder):
#   gnuplot pcm.gp                                           # the 10 s runs (statistics 5-10 s shaded)
#   gnuplot -e "PCM='reference_0.9_pcm_series.csv'; EXACT='reference_0.9_exact_series.csv'; TMAX=0.824; OUT='reference_0.9_pcm.png'; WINDOW=0" pcm.gp
if (!exists("PCM")) PCM = 'reference_0.9_pcm_10s_series.csv'
if (!exists("EXACT")) EXACT = 'reference_0.9_exact_10s_series.csv'
if (!exists("TMAX")) TMAX = 10
if (!exists("OUT")) OUT = 'reference_0.9_pcm_10s.png'
if (!exists("WINDOW")) WINDOW = 5  # start of the statistics window, 0 for none
set datafile separator ','
set datafile columnheaders
set terminal pngcairo size 1100,1100 font 'DejaVu Sans,11'
set output OUT
set multiplot layout 3,1 title sprintf('Reference bed, 0.9 m/s, 26x2x140 cells (S_c/d_p 2.38), %g s: PCM with the seed''s clamp 0.35 against the exact method', TMAX)
set xlabel 'time (s)'
set xrange [0:TMAX]
if (WINDOW > 0) set object 1 rect from WINDOW,graph 0 to TMAX,graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid noborder
set key top right opaque box
set ylabel 'pressure at 45 mm (Pa)'
plot PCM using 'time':'pressure_z45mm' with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT using 'time':'pressure_z45mm' with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
set ylabel 'largest cell pressure (Pa)'
plot PCM using 'time':'max_pressure' with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT using 'time':'max_pressure' with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
set ylabel 'psi_m (normalised net mass flow)'
set logscale y
set format y '10^{%L}'
set key bottom right opaque box
shown(x) = x > 1e-14 ? x : 1e-14
plot PCM using 'time':(shown(column('psi_m'))) with lines lw 1 lc rgb '#d7301f' title 'PCM, clamp 0.35', \
     EXACT using 'time':(shown(column('psi_m'))) with lines lw 1.2 lc rgb '#1f5fbf' title 'exact'
unset multiplot
