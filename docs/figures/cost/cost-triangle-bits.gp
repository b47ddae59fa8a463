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
set label 1 'moller_trumbore_fma f32 batch8' at first 0.125585, first 5.32907 left font ',8'
set label 2 'moller_trumbore_fma_1ray f32 batch8' at first 0.300328, first 12.3412 left font ',8'
set arrow from first 0.81875, first 5.32907 to first 2.27822, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'moller_trumbore f32 batch8' at first 0.417504, first 8.322 left font ',8'
set arrow from first 0.87946, first 5.25083 to first 1.89087, first 8.322 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.36574, first 17.768 left font ',8'
set arrow from first 0.8891, first 5.25083 to first 2.20606, first 17.768 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.4931, first 2.94562 left font ',8'
set arrow from first 1.0387, first 4.66849 to first 2.23324, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.52898, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.226915, first 7.4836e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 4.2342, first 7.4836e-07 left font ',8'
set label 9 'segura_feito_accurate f32 batch8' at first 0.572233, first 7.4836e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.73481, first 12.3412 left font ',8'
set arrow from first 11.185, first 5.32907 to first 26.9686, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 12.9743, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.7107, first 7.67244 left font ',8'
set arrow from first 12.251, first 5.25083 to first 13.433, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'moller_trumbore f64 scalar' at first 2.47829, first 0.00354408 left font ',8'
set label 14 'segura_feito f64 scalar' at first 13.8517, first 0.0892397 left font ',8'
set label 15 'segura_feito f32 scalar' at first 6.6168, first 20.6857 left font ',8'
set arrow from first 12.79, first 8.93234 to first 25.2337, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 7.11939, first 2.94562 left font ',8'
set arrow from first 12.995, first 4.66849 to first 24.2102, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.1862, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 18.5813, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 19.0099, first 7.4836e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 4.70246, first 0.00656169 left font ',8'
set arrow from first 17.534, first 0.00449065 to first 15.9912, first 0.00656169 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.1311, first 1.18607e-06 left font ',8'
set arrow from first 26.295, first 7.4836e-07 to first 63.4009, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 15.4106, first 4.72183e-07 left font ',8'
set arrow from first 31.545, first 7.4836e-07 to first 65.9068, first 4.72183e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 17.7772, first 1.73307e-06 left font ',8'
set arrow from first 44.472, first 7.4836e-07 to first 113.553, first 1.73307e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 59.8701, first 7.4836e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1035, first 7.4836e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
