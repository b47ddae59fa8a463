# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 5e-07)'
set title 'sphere: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [1e-07:10]
set label 1 'stable f32 batch8' at first 2.15142, first 0.050054 left font ',8'
set label 2 'stable_accurate f32 batch8' at first 6.22567, first 8e-06 left font ',8'
set label 3 'algebraic f32 scalar' at first 8.25007, first 0.115744 left font ',8'
set label 4 'geometric f32 scalar' at first 2.69706, first 0.11525 left font ',8'
set label 5 'algebraic f64 scalar' at first 8.79883, first 0.004992 left font ',8'
set label 6 'geometric f64 scalar' at first 2.87845, first 0.004992 left font ',8'
set label 7 'stable f32 scalar' at first 11.3308, first 0.050054 left font ',8'
set label 8 'stable f64 scalar' at first 12.5604, first 2.5e-05 left font ',8'
set label 9 'stable_accurate f32 scalar' at first 24.9156, first 8e-06 left font ',8'
set label 10 'exact_filtered exact peer' at first 44.7274, first 5e-07 left font ',8'
set label 11 'stable_accurate f64 scalar' at first 64.4745, first 5e-06 left font ',8'
set label 12 'exact_unfiltered exact peer' at first 4783.82, first 5e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-sphere-error.png'
plot 'cost-sphere-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-sphere-error.svg'
replot
set output
