# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 2.1e-07)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-07:10]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.270077, first 0.124151 left font ',8'
set arrow from first 0.73628, first 0.186951 to first 2.04874, first 0.124151 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.123319, first 0.186951 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.173676, first 0.26333 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.356884, first 0.396532 left font ',8'
set arrow from first 0.86757, first 0.26333 to first 2.15264, first 0.396532 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.483415, first 0.670736 left font ',8'
set arrow from first 1.0183, first 0.226967 to first 2.18938, first 0.670736 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.51947, first 0.226967 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.214881, first 2.11742e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 4.11288, first 2.11742e-06 left font ',8'
set label 9 'segura_feito_accurate f32 batch8' at first 0.55924, first 2.11742e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.63787, first 0.124151 left font ',8'
set arrow from first 10.956, first 0.186951 to first 26.4164, first 0.124151 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.83433, first 7.62273e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 5.6616, first 0.396532 left font ',8'
set arrow from first 11.926, first 0.26333 to first 25.6413, first 0.396532 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'moller_trumbore f64 scalar' at first 5.69341, first 0.000117177 left font ',8'
set arrow from first 11.993, first 7.78154e-05 to first 25.7853, first 0.000117177 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'segura_feito f64 scalar' at first 6.23242, first 3.1885e-07 left font ',8'
set arrow from first 12.047, first 2.11742e-07 to first 23.7679, first 3.1885e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'segura_feito f32 scalar' at first 13.7768, first 0.200587 left font ',8'
set arrow from first 12.31, first 0.281001 to first 13.4976, first 0.200587 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'watertight f32 scalar' at first 6.8871, first 0.670736 left font ',8'
set arrow from first 12.571, first 0.226967 to first 23.4203, first 0.670736 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 9.38838, first 1.24201 left font ',8'
set arrow from first 15.725, first 0.300006 to first 26.8831, first 1.24201 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'segura_feito_accurate f32 scalar' at first 6.50697, first 1.40615e-07 left font ',8'
set arrow from first 16.278, first 2.11742e-07 to first 41.5635, first 1.40615e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 19 'badouel f64 scalar' at first 18.3071, first 8.15209e-05 left font ',8'
set label 20 'watertight f64 scalar' at first 18.6921, first 4.76421e-06 left font ',8'
set label 21 'exact_filtered exact peer' at first 8.62593, first 4.46674e-07 left font ',8'
set arrow from first 17.657, first 2.11742e-07 to first 36.8907, first 4.46674e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'watertight_accurate f32 scalar' at first 10.823, first 3.1885e-06 left font ',8'
set arrow from first 25.567, first 2.11742e-06 to first 61.6456, first 3.1885e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 47.4005, first 2.11742e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 58.6905, first 2.11742e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1027.03, first 2.11742e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
