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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.272314, first 8.44601 left font ',8'
set arrow from first 0.74238, first 5.32907 to first 2.06572, first 8.44601 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.123174, first 5.32907 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.402635, first 3.31305 left font ',8'
set arrow from first 0.84814, first 5.25083 to first 1.82353, first 3.31305 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.354095, first 12.16 left font ',8'
set arrow from first 0.86079, first 5.25083 to first 2.13582, first 12.16 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.478905, first 2.01591 left font ',8'
set arrow from first 1.0088, first 4.66849 to first 2.16895, first 2.01591 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.48847, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.227192, first 7.4836e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.54507, first 1.18607e-06 left font ',8'
set arrow from first 3.6499, first 7.4836e-07 to first 8.80042, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.555913, first 7.4836e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.65861, first 12.3412 left font ',8'
set arrow from first 11.005, first 5.32907 to first 26.5346, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.79494, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.4567, first 7.67244 left font ',8'
set arrow from first 12.024, first 5.25083 to first 13.1841, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 13.5037, first 0.0892397 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 2.47024, first 0.00517857 left font ',8'
set arrow from first 12.267, first 0.00354408 to first 11.1876, first 0.00517857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 6.41659, first 20.6857 left font ',8'
set arrow from first 12.403, first 8.93234 to first 24.4702, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 6.92545, first 2.94562 left font ',8'
set arrow from first 12.641, first 4.66849 to first 23.5507, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 17.5472, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 18.1112, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 18.3306, first 7.4836e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 19.1554, first 0.00307329 left font ',8'
set arrow from first 17.116, first 0.00449065 to first 18.7673, first 0.00307329 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'exact_filtered exact peer' at first 4.57741, first 7.4836e-07 left font ',8'
set label 22 'watertight_accurate f32 scalar' at first 10.82, first 1.18607e-06 left font ',8'
set arrow from first 25.56, first 7.4836e-07 to first 61.6287, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 16.951, first 4.72183e-07 left font ',8'
set arrow from first 42.405, first 7.4836e-07 to first 108.275, first 4.72183e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 58.5663, first 7.4836e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1000.9, first 7.4836e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
