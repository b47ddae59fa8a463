# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 1.9e-07)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-07:100]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.282974, first 8.44601 left font ',8'
set arrow from first 0.77144, first 5.32907 to first 2.14658, first 8.44601 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.126551, first 5.32907 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.422906, first 3.31305 left font ',8'
set arrow from first 0.89084, first 5.25083 to first 1.91533, first 3.31305 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.368661, first 12.16 left font ',8'
set arrow from first 0.8962, first 5.25083 to first 2.22368, first 12.16 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.498654, first 2.01591 left font ',8'
set arrow from first 1.0504, first 4.66849 to first 2.25839, first 2.01591 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.54521, first 4.66849 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.230186, first 1.8709e-07 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 4.2943, first 1.8709e-07 left font ',8'
set label 9 'segura_feito_accurate f32 batch8' at first 0.578886, first 1.8709e-06 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.84953, first 12.3412 left font ',8'
set arrow from first 11.456, first 5.32907 to first 27.622, first 12.3412 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.87244, first 0.00282546 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.8999, first 7.67244 left font ',8'
set arrow from first 12.42, first 5.25083 to first 13.6183, first 7.67244 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 14.0039, first 0.0892397 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 2.52239, first 0.00517857 left font ',8'
set arrow from first 12.526, first 0.00354408 to first 11.4238, first 0.00517857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'watertight f32 scalar' at first 7.04872, first 2.94562 left font ',8'
set arrow from first 12.866, first 4.66849 to first 23.9699, first 2.94562 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'segura_feito f32 scalar' at first 6.65612, first 20.6857 left font ',8'
set arrow from first 12.866, first 8.93234 to first 25.3837, first 20.6857 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.3048, first 4.22809 left font ',8'
set label 18 'badouel f64 scalar' at first 19.0692, first 0.00616328 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 19.246, first 1.8709e-06 left font ',8'
set label 20 'watertight f64 scalar' at first 19.8683, first 0.00307329 left font ',8'
set arrow from first 17.753, first 0.00449065 to first 19.4658, first 0.00307329 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.1434, first 2.96518e-07 left font ',8'
set arrow from first 26.324, first 1.8709e-07 to first 63.4708, first 2.96518e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 16.6148, first 1.18046e-07 left font ',8'
set arrow from first 34.01, first 1.8709e-07 to first 71.057, first 1.18046e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 17.6249, first 4.33268e-07 left font ',8'
set arrow from first 44.091, first 1.8709e-07 to first 112.58, first 4.33268e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 60.1824, first 1.8709e-07 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1120.72, first 1.8709e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
