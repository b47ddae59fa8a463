# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 0.0039)'
set title 'box: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [0.001:1]
set label 1 'slab_robust f32 batch8' at first 4.01063, first 0.069113 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.90028, first 0.00460093 left font ',8'
set arrow from first 3.9419, first 0.0039462 to first 8.31565, first 0.00460093 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.336, first 0.00338464 left font ',8'
set arrow from first 9.0188, first 0.0039462 to first 13.0552, first 0.00338464 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 10.3399, first 0.00447797 left font ',8'
set arrow from first 9.4267, first 0.0039462 to first 10.1676, first 0.00447797 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab f32 scalar' at first 13.2437, first 0.039462 left font ',8'
set label 6 'slab_naive f32 scalar' at first 4.16147, first 0.040409 left font ',8'
set label 7 'slab_robust f32 scalar' at first 15.1117, first 0.069113 left font ',8'
set label 8 'slab_robust_accurate f32 scalar' at first 16.1801, first 0.00347758 left font ',8'
set arrow from first 14.751, first 0.0039462 to first 15.9103, first 0.00347758 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'slab_robust f64 scalar' at first 29.8329, first 0.00447797 left font ',8'
set arrow from first 27.198, first 0.0039462 to first 29.3355, first 0.00447797 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust_accurate f64 scalar' at first 14.0895, first 0.00522093 left font ',8'
set arrow from first 29.227, first 0.0039462 to first 61.6559, first 0.00522093 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'exact_filtered exact peer' at first 58.4088, first 0.0039462 left font ',8'
set label 12 'exact_unfiltered exact peer' at first 1770.47, first 0.0039462 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-error.png'
plot 'cost-box-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-error.svg'
replot
set output
