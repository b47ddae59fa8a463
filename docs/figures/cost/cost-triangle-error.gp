# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 4.8e-07)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-07:10]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.299514, first 0.123903 left font ',8'
set arrow from first 0.81653, first 0.186577 to first 2.27204, first 0.123903 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.133543, first 0.186577 left font ',8'
set label 3 'moller_trumbore_1ray f32 batch8' at first 0.142693, first 0.263077 left font ',8'
set label 4 'moller_trumbore f32 batch8' at first 0.457034, first 0.396151 left font ',8'
set arrow from first 0.96273, first 0.263077 to first 2.0699, first 0.396151 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.528704, first 0.670872 left font ',8'
set arrow from first 1.1137, first 0.227013 to first 2.39449, first 0.670872 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.65925, first 0.227013 left font ',8'
set label 7 'moller_trumbore_fma f32 scalar' at first 4.99092, first 0.123903 left font ',8'
set arrow from first 11.79, first 0.186577 to first 28.4273, first 0.123903 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'moller_trumbore_fma f64 scalar' at first 1.97652, first 7.83447e-05 left font ',8'
set label 9 'moller_trumbore f32 scalar' at first 6.11069, first 0.396151 left font ',8'
set arrow from first 12.872, first 0.263077 to first 27.6752, first 0.396151 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'moller_trumbore f64 scalar' at first 6.12636, first 0.000117974 left font ',8'
set arrow from first 12.905, first 7.83447e-05 to first 27.7461, first 0.000117974 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'segura_feito f64 scalar' at first 3.0929, first 4.76421e-07 left font ',8'
set label 12 'segura_feito f32 scalar' at first 14.8601, first 0.200445 left font ',8'
set arrow from first 13.278, first 0.280802 to first 14.559, first 0.200445 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'watertight f32 scalar' at first 7.42345, first 0.670872 left font ',8'
set arrow from first 13.55, first 0.227013 to first 25.2442, first 0.670872 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'badouel f32 scalar' at first 9.87496, first 1.24295 left font ',8'
set arrow from first 16.54, first 0.300233 to first 28.2764, first 1.24295 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'badouel f64 scalar' at first 19.1867, first 6.31043e-05 left font ',8'
set arrow from first 17.144, first 8.84025e-05 to first 18.798, first 6.31043e-05 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f64 scalar' at first 20.194, first 4.76421e-06 left font ',8'
set label 17 'exact_filtered exact peer' at first 39.2453, first 4.76421e-07 left font ',8'
set label 18 'exact_unfiltered exact peer' at first 1213.05, first 4.76421e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
