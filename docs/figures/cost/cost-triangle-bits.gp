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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.279335, first 8.44601 left font ',8'
set arrow from first 0.76152, first 5.32907 to first 2.11897, first 8.44601 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.124173, first 5.32907 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.408992, first 3.31305 left font ',8'
set arrow from first 0.86153, first 5.25083 to first 1.85232, first 3.31305 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.36101, first 12.16 left font ',8'
set arrow from first 0.8776, first 5.25083 to first 2.17753, first 12.16 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.488732, first 2.01591 left font ',8'
set arrow from first 1.0295, first 4.66849 to first 2.21346, first 2.01591 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.51063, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.225869, first 7.4836e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 4.17197, first 7.4836e-07 left font ',8'
set label 9 'segura_feito_accurate f32 batch8' at first 0.565122, first 7.4836e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.71661, first 12.3412 left font ',8'
set arrow from first 11.142, first 5.32907 to first 26.8649, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.83257, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.591, first 7.67244 left font ',8'
set arrow from first 12.144, first 5.25083 to first 13.3156, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 13.6447, first 0.0892397 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 2.49279, first 0.00517857 left font ',8'
set arrow from first 12.379, first 0.00354408 to first 11.2898, first 0.00517857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 6.50299, first 20.6857 left font ',8'
set arrow from first 12.57, first 8.93234 to first 24.7997, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 7.03009, first 2.94562 left font ',8'
set arrow from first 12.832, first 4.66849 to first 23.9065, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.0597, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 18.2892, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 18.7995, first 7.4836e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 19.011, first 0.00307329 left font ',8'
set arrow from first 16.987, first 0.00449065 to first 18.6259, first 0.00307329 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.0279, first 1.18607e-06 left font ',8'
set arrow from first 26.051, first 7.4836e-07 to first 62.8126, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 15.2992, first 4.72183e-07 left font ',8'
set arrow from first 31.317, first 7.4836e-07 to first 65.4305, first 4.72183e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 17.2376, first 1.73307e-06 left font ',8'
set arrow from first 43.122, first 7.4836e-07 to first 110.106, first 1.73307e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 59.3934, first 7.4836e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1016.16, first 7.4836e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
