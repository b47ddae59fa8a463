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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.289602, first 8.44601 left font ',8'
set arrow from first 0.78951, first 5.32907 to first 2.19686, first 8.44601 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.129, first 5.32907 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.42565, first 3.31305 left font ',8'
set arrow from first 0.89662, first 5.25083 to first 1.92776, first 3.31305 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.373733, first 12.16 left font ',8'
set arrow from first 0.90853, first 5.25083 to first 2.25427, first 12.16 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.506962, first 2.01591 left font ',8'
set arrow from first 1.0679, first 4.66849 to first 2.29602, first 2.01591 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.55965, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.235764, first 7.4836e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 4.33201, first 7.4836e-07 left font ',8'
set label 9 'segura_feito_accurate f32 batch8' at first 0.585468, first 7.4836e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.99981, first 12.3412 left font ',8'
set arrow from first 11.811, first 5.32907 to first 28.478, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.97235, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 14.1517, first 7.67244 left font ',8'
set arrow from first 12.645, first 5.25083 to first 13.865, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 14.4415, first 0.0892397 left font ',8'
set label 14 'segura_feito f32 scalar' at first 6.85892, first 20.6857 left font ',8'
set arrow from first 13.258, first 8.93234 to first 26.1571, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'watertight f32 scalar' at first 7.34127, first 2.94562 left font ',8'
set arrow from first 13.4, first 4.66849 to first 24.9647, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'moller_trumbore f64 scalar' at first 2.72054, first 0.00517857 left font ',8'
set arrow from first 13.51, first 0.00354408 to first 12.3213, first 0.00517857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 19.1408, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 19.405, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 19.9757, first 7.4836e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 20.3372, first 0.00307329 left font ',8'
set arrow from first 18.172, first 0.00449065 to first 19.9252, first 0.00307329 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.6209, first 1.18607e-06 left font ',8'
set arrow from first 27.452, first 7.4836e-07 to first 66.1906, first 1.18607e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 16.0926, first 4.72183e-07 left font ',8'
set arrow from first 32.941, first 7.4836e-07 to first 68.8235, first 4.72183e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 17.9647, first 1.73307e-06 left font ',8'
set arrow from first 44.941, first 7.4836e-07 to first 114.75, first 1.73307e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 63.4458, first 7.4836e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1061.25, first 7.4836e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
