# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 2.1e-05)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [0.1:39810.7]
set yrange [1e-05:100]
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.270077, first 7.62684 left font ',8'
set arrow from first 0.73628, first 5.33076 to first 2.04874, first 7.62684 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.123319, first 5.33076 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.409434, first 3.66333 left font ',8'
set arrow from first 0.86246, first 5.24121 to first 1.85431, first 3.66333 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.356884, first 10.0714 left font ',8'
set arrow from first 0.86757, first 5.24121 to first 2.15264, first 10.0714 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.483415, first 2.42236 left font ',8'
set arrow from first 1.0183, first 4.65477 to first 2.18938, first 2.42236 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 0.743825, first 1.80357 left font ',8'
set arrow from first 1.3577, first 4.65477 to first 2.52945, first 1.80357 nohead lw 0.5 lc rgb '#aaaaaa'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.214881, first 0.000212695 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.55569, first 0.000304308 left font ',8'
set arrow from first 3.675, first 0.000212695 to first 8.86094, first 0.000304308 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 1.5657, first 0.000152588 left font ',8'
set arrow from first 3.9168, first 0.000218311 to first 10.001, first 0.000152588 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'moller_trumbore_fma f32 scalar' at first 1.75427, first 5.33076 left font ',8'
set label 11 'moller_trumbore_fma f64 scalar' at first 12.821, first 0.00268321 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 13.347, first 7.03941 left font ',8'
set arrow from first 11.926, first 5.24121 to first 13.0766, first 7.03941 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'moller_trumbore f64 scalar' at first 13.422, first 0.00349467 left font ',8'
set label 14 'segura_feito f64 scalar' at first 13.4824, first 0.0894084 left font ',8'
set label 15 'segura_feito f32 scalar' at first 2.94391, first 8.91227 left font ',8'
set label 16 'watertight f32 scalar' at first 6.8871, first 3.25344 left font ',8'
set arrow from first 12.571, first 4.65477 to first 23.4203, first 3.25344 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 17.5987, first 4.21629 left font ',8'
set label 18 'segura_feito_accurate f32 scalar' at first 18.2175, first 0.000293211 left font ',8'
set arrow from first 16.278, first 0.000218311 to first 17.8485, first 0.000293211 nohead lw 0.5 lc rgb '#aaaaaa'
set label 19 'badouel f64 scalar' at first 18.3071, first 0.00618583 left font ',8'
set label 20 'watertight f64 scalar' at first 4.47933, first 0.00602352 left font ',8'
set arrow from first 16.702, first 0.00448483 to first 15.2324, first 0.00602352 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'exact_filtered exact peer' at first 19.7609, first 2.12695e-05 left font ',8'
set label 22 'watertight_accurate f32 scalar' at first 10.823, first 0.000148663 left font ',8'
set arrow from first 25.567, first 0.000212695 to first 61.6456, first 0.000148663 nohead lw 0.5 lc rgb '#aaaaaa'
set label 23 'segura_feito_accurate f64 scalar' at first 16.9306, first 0.000408713 left font ',8'
set arrow from first 42.354, first 0.000212695 to first 108.145, first 0.000408713 nohead lw 0.5 lc rgb '#aaaaaa'
set label 24 'watertight_accurate f64 scalar' at first 58.6905, first 0.000212695 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1027.03, first 2.12695e-05 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
