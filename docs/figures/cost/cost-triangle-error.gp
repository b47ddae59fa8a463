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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.289602, first 0.117722 left font ',8'
set arrow from first 0.78951, first 0.186577 to first 2.19686, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.129, first 0.186577 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.180555, first 0.263077 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.373733, first 0.416949 left font ',8'
set arrow from first 0.90853, first 0.263077 to first 2.25427, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.506962, first 0.76818 left font ',8'
set arrow from first 1.0679, first 0.227013 to first 2.29602, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.55965, first 0.227013 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.235764, first 3.70549e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.63858, first 5.87281e-06 left font ',8'
set arrow from first 3.8708, first 3.70549e-06 to first 9.33304, first 5.87281e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.585468, first 5.29356e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.99981, first 0.117722 left font ',8'
set arrow from first 11.811, first 0.186577 to first 28.478, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.97235, first 7.83447e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 6.00293, first 0.416949 left font ',8'
set arrow from first 12.645, first 0.263077 to first 27.1871, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 3.08597, first 5.29356e-08 left font ',8'
set label 14 'segura_feito f32 scalar' at first 14.8377, first 0.192174 left font ',8'
set arrow from first 13.258, first 0.280802 to first 14.5371, first 0.192174 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'watertight f32 scalar' at first 7.34127, first 0.76818 left font ',8'
set arrow from first 13.4, first 0.227013 to first 24.9647, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'moller_trumbore f64 scalar' at first 6.41357, first 0.000124168 left font ',8'
set arrow from first 13.51, first 7.83447e-05 to first 29.0469, first 0.000124168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 19.1408, first 0.300233 left font ',8'
set label 18 'badouel f64 scalar' at first 19.405, first 8.84025e-05 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 7.13496, first 8.38973e-07 left font ',8'
set arrow from first 17.849, first 5.29356e-07 to first 45.5748, first 8.38973e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 20 'watertight f64 scalar' at first 9.95564, first 7.55076e-06 left font ',8'
set arrow from first 18.172, first 4.76421e-06 to first 33.8552, first 7.55076e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.6209, first 2.33801e-06 left font ',8'
set arrow from first 27.452, first 3.70549e-06 to first 66.1906, first 2.33801e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 36.866, first 5.29356e-08 left font ',8'
set label 23 'segura_feito_accurate f64 scalar' at first 50.2958, first 5.29356e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 63.4458, first 3.70549e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1061.25, first 5.29356e-08 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
