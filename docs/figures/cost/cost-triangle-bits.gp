# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 0.00028)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [0.0001:100]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.299514, first 7.24411 left font ',8'
set arrow from first 0.81653, first 5.32907 to first 2.27204, first 7.24411 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.133543, first 5.32907 left font ',8'
set label 3 'moller_trumbore_1ray f32 batch8' at first 0.142693, first 4.07778 left font ',8'
set arrow from first 0.94373, first 5.25083 to first 0.860692, first 4.07778 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore f32 batch8' at first 0.457034, first 9.19104 left font ',8'
set arrow from first 0.96273, first 5.25083 to first 2.0699, first 9.19104 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 1.2464, first 3.62554 left font ',8'
set arrow from first 1.1137, first 4.66849 to first 1.22115, first 3.62554 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.65925, first 4.66849 left font ',8'
set label 7 'moller_trumbore_fma f32 scalar' at first 4.99092, first 7.24411 left font ',8'
set arrow from first 11.79, first 5.32907 to first 28.4273, first 7.24411 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'moller_trumbore_fma f64 scalar' at first 13.8148, first 0.00282546 left font ',8'
set label 9 'moller_trumbore f32 scalar' at first 14.4057, first 5.25083 left font ',8'
set label 10 'moller_trumbore f64 scalar' at first 14.4427, first 0.00354408 left font ',8'
set label 11 'segura_feito f64 scalar' at first 14.474, first 0.0892397 left font ',8'
set label 12 'segura_feito f32 scalar' at first 6.86927, first 12.1422 left font ',8'
set arrow from first 13.278, first 8.93234 to first 26.1965, first 12.1422 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'watertight f32 scalar' at first 7.42345, first 3.43434 left font ',8'
set arrow from first 13.55, first 4.66849 to first 25.2442, first 3.43434 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'badouel f32 scalar' at first 9.87496, first 2.4155 left font ',8'
set arrow from first 16.54, first 4.22809 to first 28.2764, first 2.4155 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'badouel f64 scalar' at first 19.1867, first 0.00616328 left font ',8'
set label 16 'watertight f64 scalar' at first 20.194, first 0.00449065 left font ',8'
set label 17 'exact_filtered exact peer' at first 39.2453, first 0.000282546 left font ',8'
set label 18 'exact_unfiltered exact peer' at first 1213.05, first 0.000282546 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
