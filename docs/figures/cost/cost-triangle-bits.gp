# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 7.5e-07)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-07:100]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.272549, first 8.44601 left font ',8'
set arrow from first 0.74302, first 5.32907 to first 2.0675, first 8.44601 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.123239, first 5.32907 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.404354, first 3.31305 left font ',8'
set arrow from first 0.85176, first 5.25083 to first 1.83131, first 3.31305 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.355172, first 12.16 left font ',8'
set arrow from first 0.86341, first 5.25083 to first 2.14232, first 12.16 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.481231, first 2.01591 left font ',8'
set arrow from first 1.0137, first 4.66849 to first 2.17949, first 2.01591 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.49776, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.224896, first 7.4836e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.55011, first 1.18607e-06 left font ',8'
set arrow from first 3.6618, first 7.4836e-07 to first 8.82911, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.557569, first 7.4836e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.63829, first 12.3412 left font ',8'
set arrow from first 10.957, first 5.32907 to first 26.4188, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.80839, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.4567, first 7.67244 left font ',8'
set arrow from first 12.024, first 5.25083 to first 13.1841, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 13.5865, first 0.0892397 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 2.46057, first 0.00517857 left font ',8'
set arrow from first 12.219, first 0.00354408 to first 11.1439, first 0.00517857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 6.44401, first 20.6857 left font ',8'
set arrow from first 12.456, first 8.93234 to first 24.5748, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 6.89313, first 2.94562 left font ',8'
set arrow from first 12.582, first 4.66849 to first 23.4408, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 17.5763, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 18.2813, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 18.4638, first 7.4836e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 19.1263, first 0.00307329 left font ',8'
set arrow from first 17.09, first 0.00449065 to first 18.7388, first 0.00307329 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'exact_filtered exact peer' at first 8.58294, first 4.72183e-07 left font ',8'
set arrow from first 17.569, first 7.4836e-07 to first 36.7068, first 4.72183e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'watertight_accurate f32 scalar' at first 10.9351, first 1.18607e-06 left font ',8'
set arrow from first 25.832, first 7.4836e-07 to first 62.2845, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 47.762, first 5.12159e-07 left font ',8'
set arrow from first 42.677, first 7.4836e-07 to first 46.7944, first 5.12159e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 58.92, first 7.4836e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 997.041, first 7.4836e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
