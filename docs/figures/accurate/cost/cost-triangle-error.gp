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
set label 1 'moller_trumbore_fma_1ray f32 batch8' at first 0.282974, first 0.117722 left font ',8'
set arrow from first 0.77144, first 0.186577 to first 2.14658, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 2 'moller_trumbore_fma f32 batch8' at first 0.126551, first 0.186577 left font ',8'
set label 3 'moller_trumbore f32 batch8' at first 0.179391, first 0.263077 left font ',8'
set label 4 'moller_trumbore_1ray f32 batch8' at first 0.368661, first 0.416949 left font ',8'
set arrow from first 0.8962, first 0.263077 to first 2.22368, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'watertight_1ray f32 batch8' at first 0.498654, first 0.76818 left font ',8'
set arrow from first 1.0504, first 0.227013 to first 2.25839, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'watertight f32 batch8' at first 1.54521, first 0.227013 left font ',8'
set label 7 'watertight_accurate_1ray f32 batch8' at first 0.230186, first 3.70549e-06 left font ',8'
set label 8 'watertight_accurate f32 batch8' at first 1.62431, first 5.87281e-06 left font ',8'
set arrow from first 3.8371, first 3.70549e-06 to first 9.25178, first 5.87281e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'segura_feito_accurate f32 batch8' at first 0.578886, first 5.29356e-07 left font ',8'
set label 10 'moller_trumbore_fma f32 scalar' at first 4.84953, first 0.117722 left font ',8'
set arrow from first 11.456, first 0.186577 to first 27.622, first 0.117722 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'moller_trumbore_fma f64 scalar' at first 1.87244, first 7.83447e-05 left font ',8'
set label 12 'moller_trumbore f32 scalar' at first 5.89612, first 0.416949 left font ',8'
set arrow from first 12.42, first 0.263077 to first 26.7034, first 0.416949 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'segura_feito f64 scalar' at first 2.99246, first 5.29356e-08 left font ',8'
set label 14 'moller_trumbore f64 scalar' at first 5.94644, first 0.000124168 left font ',8'
set arrow from first 12.526, first 7.83447e-05 to first 26.9313, first 0.000124168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 15 'watertight f32 scalar' at first 7.04872, first 0.76818 left font ',8'
set arrow from first 12.866, first 0.227013 to first 23.9699, first 0.76818 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'segura_feito f32 scalar' at first 14.399, first 0.192174 left font ',8'
set arrow from first 12.866, first 0.280802 to first 14.1073, first 0.192174 nohead lw 0.5 lc rgb '#aaaaaa'
set label 17 'badouel f32 scalar' at first 18.3048, first 0.300233 left font ',8'
set label 18 'badouel f64 scalar' at first 19.0692, first 8.84025e-05 left font ',8'
set label 19 'segura_feito_accurate f32 scalar' at first 6.87433, first 8.38973e-07 left font ',8'
set arrow from first 17.197, first 5.29356e-07 to first 43.91, first 8.38973e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 20 'watertight f64 scalar' at first 9.72609, first 7.55076e-06 left font ',8'
set arrow from first 17.753, first 4.76421e-06 to first 33.0746, first 7.55076e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 21 'watertight_accurate f32 scalar' at first 11.1434, first 2.33801e-06 left font ',8'
set arrow from first 26.324, first 3.70549e-06 to first 63.4708, first 2.33801e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 22 'exact_filtered exact peer' at first 38.0623, first 5.29356e-08 left font ',8'
set label 23 'segura_feito_accurate f64 scalar' at first 49.3445, first 5.29356e-07 left font ',8'
set label 24 'watertight_accurate f64 scalar' at first 60.1824, first 3.70549e-06 left font ',8'
set label 25 'exact_unfiltered exact peer' at first 1120.72, first 5.29356e-08 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-triangle-error.png'
plot 'cost-triangle-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-triangle-error.svg'
replot
set output
