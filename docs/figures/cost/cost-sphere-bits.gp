# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 0.0015)'
set title 'sphere: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [0.001:100]
set label 1 'stable f32 batch8' at first 2.26089, first 6.44446 left font ',8'
set label 2 'algebraic f32 scalar' at first 9.1007, first 8.06925 left font ',8'
set label 3 'geometric f32 scalar' at first 2.96223, first 8.06195 left font ',8'
set label 4 'algebraic f64 scalar' at first 9.69246, first 0.018167 left font ',8'
set label 5 'geometric f64 scalar' at first 3.15517, first 0.018167 left font ',8'
set label 6 'stable f32 scalar' at first 12.5494, first 6.44446 left font ',8'
set label 7 'stable f64 scalar' at first 13.8667, first 0.0150139 left font ',8'
set label 8 'exact_filtered exact peer' at first 140.379, first 0.00150139 left font ',8'
set label 9 'exact_unfiltered exact peer' at first 6330.97, first 0.00150139 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-sphere-bits.png'
plot 'cost-sphere-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-sphere-bits.svg'
replot
set output
