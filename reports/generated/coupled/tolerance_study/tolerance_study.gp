# Speed against error of the tolerance study: gnuplot tolerance_study.gp (reads tolerance_study.dat,
# written by analyze_tolerance.py). Error bars: one batch-means standard error.
set terminal pngcairo size 1500,480 font ",11"
set output "tolerance_study.png"
set multiplot layout 1,3 title "Reference bed, 2 s from the 5 s state: SIMPLE tolerance against cost (one thread per run)"
set xlabel "wall s per simulated s"
set grid
set key off
set offsets graph 0.08, graph 0.08, graph 0.1, graph 0.1
set ylabel "mean p(5 mm), Pa"
plot "tolerance_study.dat" using 2:3:4 with yerrorbars pt 7 ps 1.2 lc rgb "#1f77b4", \
     "" using 2:3:1 with labels offset 0,1.2 font ",9"
set ylabel "SD of p(45 mm), Pa"
plot "tolerance_study.dat" using 2:5:6 with yerrorbars pt 7 ps 1.2 lc rgb "#d62728", \
     "" using 2:5:1 with labels offset 0,1.2 font ",9"
set ylabel "dominant frequency of p(45 mm), Hz"
plot "tolerance_study.dat" using 2:7:8 with yerrorbars pt 7 ps 1.2 lc rgb "#2ca02c", \
     "" using 2:7:1 with labels offset 0,1.2 font ",9"
unset multiplot
