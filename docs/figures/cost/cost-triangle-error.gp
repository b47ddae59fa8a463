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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.279335, first 0.117722 left font ',8'
set arrow from first 0.76152, first 0.186577 to first 2.11897, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.124173, first 0.186577 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.173488, first 0.263077 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.36101, first 0.416949 left font ',8'
set arrow from first 0.8776, first 0.263077 to first 2.17753, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.488732, first 0.76818 left font ',8'
set arrow from first 1.0295, first 0.227013 to first 2.21346, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.51063, first 0.227013 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.225869, first 3.70549e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.57804, first 5.87281e-06 left font ',8'
set arrow from first 3.7278, first 3.70549e-06 to first 8.98824, first 5.87281e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.565122, first 5.29356e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.71661, first 0.117722 left font ',8'
set arrow from first 11.142, first 0.186577 to first 26.8649, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.83257, first 7.83447e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 5.76509, first 0.416949 left font ',8'
set arrow from first 12.144, first 0.263077 to first 26.11, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 2.91569, first 5.29356e-08 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 5.87665, first 0.000124168 left font ',8'
set arrow from first 12.379, first 7.83447e-05 to first 26.6152, first 0.000124168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 14.0677, first 0.192174 left font ',8'
set arrow from first 12.57, first 0.280802 to first 13.7827, first 0.192174 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 7.03009, first 0.76818 left font ',8'
set arrow from first 12.832, first 0.227013 to first 23.9065, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.0597, first 0.300233 left font ',8'
set label 18 'badouel f64 scalar' at first 18.2892, first 8.84025e-05 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 6.71484, first 8.38973e-07 left font ',8'
set arrow from first 16.798, first 5.29356e-07 to first 42.8912, first 8.38973e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 20 'watertight f64 scalar' at first 9.30644, first 7.55076e-06 left font ',8'
set arrow from first 16.987, first 4.76421e-06 to first 31.6475, first 7.55076e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.0279, first 2.33801e-06 left font ',8'
set arrow from first 26.051, first 3.70549e-06 to first 62.8126, first 2.33801e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 35.0485, first 5.29356e-08 left font ',8'
set label 23 'segura_feito_accurate f64 scalar' at first 48.2601, first 5.29356e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 59.3934, first 3.70549e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1016.16, first 5.29356e-08 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
