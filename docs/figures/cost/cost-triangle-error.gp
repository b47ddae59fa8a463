# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 5.3e-08)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-08:10]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.272549, first 0.117722 left font ',8'
set arrow from first 0.74302, first 0.186577 to first 2.0675, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.123239, first 0.186577 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.171521, first 0.263077 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.355172, first 0.416949 left font ',8'
set arrow from first 0.86341, first 0.263077 to first 2.14232, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.481231, first 0.76818 left font ',8'
set arrow from first 1.0137, first 0.227013 to first 2.17949, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.49776, first 0.227013 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.224896, first 3.70549e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.55011, first 5.87281e-06 left font ',8'
set arrow from first 3.6618, first 3.70549e-06 to first 8.82911, first 5.87281e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.557569, first 5.29356e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.63829, first 0.117722 left font ',8'
set arrow from first 10.957, first 0.186577 to first 26.4188, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.80839, first 7.83447e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 5.70812, first 0.416949 left font ',8'
set arrow from first 12.024, first 0.263077 to first 25.852, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 2.90326, first 5.29356e-08 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 5.8007, first 0.000124168 left font ',8'
set arrow from first 12.219, first 7.83447e-05 to first 26.2712, first 0.000124168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 13.9402, first 0.192174 left font ',8'
set arrow from first 12.456, first 0.280802 to first 13.6577, first 0.192174 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 6.89313, first 0.76818 left font ',8'
set arrow from first 12.582, first 0.227013 to first 23.4408, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 17.5763, first 0.300233 left font ',8'
set label 18 'badouel f64 scalar' at first 18.2813, first 8.84025e-05 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 6.59491, first 8.38973e-07 left font ',8'
set arrow from first 16.498, first 5.29356e-07 to first 42.1252, first 8.38973e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 20 'watertight f64 scalar' at first 9.36286, first 7.55076e-06 left font ',8'
set arrow from first 17.09, first 4.76421e-06 to first 31.8394, first 7.55076e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'exact_filtered exact peer' at first 19.6624, first 5.29356e-08 left font ',8'
set label 22 'watertight_accurate f32 scalar' at first 10.9351, first 2.33801e-06 left font ',8'
set arrow from first 25.832, first 3.70549e-06 to first 62.2845, first 2.33801e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 47.762, first 5.29356e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 58.92, first 3.70549e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 997.041, first 5.29356e-08 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
