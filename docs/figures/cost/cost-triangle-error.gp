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
set label 1 'moller_trumbore_fma f32 batch8' at first 0.125585, first 0.186577 left font ',8'
set label 2 'moller_trumbore_fma_1ray f32 batch8' at first 0.300328, first 0.117722 left font ',8'
set arrow from first 0.81875, first 0.186577 to first 2.27822, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'moller_trumbore f32 batch8' at first 0.177099, first 0.263077 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.36574, first 0.416949 left font ',8'
set arrow from first 0.8891, first 0.263077 to first 2.20606, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.4931, first 0.76818 left font ',8'
set arrow from first 1.0387, first 0.227013 to first 2.23324, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.52898, first 0.227013 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.226915, first 3.70549e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.60158, first 5.87281e-06 left font ',8'
set arrow from first 3.7834, first 3.70549e-06 to first 9.1223, first 5.87281e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.572233, first 5.29356e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.73481, first 0.117722 left font ',8'
set arrow from first 11.185, first 0.186577 to first 26.9686, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.85627, first 7.83447e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 5.81589, first 0.416949 left font ',8'
set arrow from first 12.251, first 0.263077 to first 26.34, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'moller_trumbore f64 scalar' at first 5.84247, first 0.000124168 left font ',8'
set arrow from first 12.307, first 7.83447e-05 to first 26.4604, first 0.000124168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'segura_feito f64 scalar' at first 2.95993, first 5.29356e-08 left font ',8'
set label 15 'segura_feito f32 scalar' at first 14.3139, first 0.192174 left font ',8'
set arrow from first 12.79, first 0.280802 to first 14.024, first 0.192174 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 7.11939, first 0.76818 left font ',8'
set arrow from first 12.995, first 0.227013 to first 24.2102, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.1862, first 0.300233 left font ',8'
set label 18 'badouel f64 scalar' at first 18.5813, first 8.84025e-05 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 6.78999, first 8.38973e-07 left font ',8'
set arrow from first 16.986, first 5.29356e-07 to first 43.3713, first 8.38973e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 20 'watertight f64 scalar' at first 9.60611, first 7.55076e-06 left font ',8'
set arrow from first 17.534, first 4.76421e-06 to first 32.6665, first 7.55076e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.1311, first 2.33801e-06 left font ',8'
set arrow from first 26.295, first 3.70549e-06 to first 63.4009, first 2.33801e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 35.3036, first 5.29356e-08 left font ',8'
set label 23 'segura_feito_accurate f64 scalar' at first 49.7709, first 5.29356e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 59.8701, first 3.70549e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1035, first 5.29356e-08 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
