# Pressure at 5 mm and bed height against the inlet velocity during the ramp (ramp_series.csv).
set datafile separator ','
set terminal pngcairo size 1100,500 font 'DejaVu Sans,11'
set output 'ramp_fluidisation.png'
set multiplot layout 1,2 title 'Reference bed, inlet ramped 0 -> 1.0 m/s over 0.4 s (exact void fraction, Gidaspow, 26x2x140 cells)'
set xlabel 'superficial velocity U (m/s)'
set ylabel 'cross-section pressure at 5 mm (Pa)'
set key left top
set arrow 1 from 0.74, graph 0 to 0.74, graph 1 nohead dt 2 lc 'gray40'
set label 1 'U_{mf} = 0.74 m/s (seed)' at 0.745, graph 0.08 left font ',9'
# Ergun (1952) for the settled bed: eps = 0.434, L = 74.5 mm above the probe, plus the gas column.
ergun(U) = 0.0745 * (150*1.8e-5*U*0.566**2/(0.434**3*1.545e-3**2) + 1.75*1.125*U**2*0.566/(0.434**3*1.545e-3)) + 5.4
plot 'ramp_series.csv' every ::1 using 2:3 with lines lw 2 lc rgb '#1f5fbf' title 'cfddem run', \
     (x < 0.8 ? ergun(x) : 1/0) with lines dt 2 lw 2 lc rgb '#d7301f' title 'Ergun, settled bed', \
     531 with lines dt 3 lw 2 lc rgb 'black' title 'bed weight / area 531 Pa'
set ylabel 'bed height, 95 % of centres + r (mm)'
unset label 1
plot 'ramp_series.csv' every ::1 using 2:($12*1000) with lines lw 2 lc rgb '#2ca25f' notitle
unset multiplot
