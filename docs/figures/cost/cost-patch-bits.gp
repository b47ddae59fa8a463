# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 4e-06)'
set title 'patch: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:398107]
set yrange [1e-06:1000]
set label 1 'bilinear f32 batch8' at first 6.38241, first 0.822881 left font ',8'
set label 2 'nearest f64 scalar' at first 3.42007, first 12.0852 left font ',8'
set label 3 'nearest f32 scalar' at first 6.82471, first 19.1624 left font ',8'
set arrow from first 11.431, first 12.0907 to first 19.5422, first 19.1624 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'two_triangles f32 scalar' at first 17.6352, first 7.35484 left font ',8'
set arrow from first 35.079, first 11.6566 to first 71.2201, first 7.35484 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'two_triangles f64 scalar' at first 41.7578, first 11.28 left font ',8'
set label 6 'reshetov f32 scalar' at first 42.5076, first 0.971121 left font ',8'
set label 7 'bilinear f32 scalar' at first 22.1759, first 0.519203 left font ',8'
set arrow from first 38.223, first 0.822881 to first 67.2447, first 0.519203 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'reshetov f64 scalar' at first 44.23, first 0.00592602 left font ',8'
set label 9 'bilinear f64 scalar' at first 48.7346, first 3.97896e-05 left font ',8'
set label 10 'exact_filtered exact peer' at first 289.625, first 3.97896e-06 left font ',8'
set label 11 'exact_unfiltered exact peer' at first 21097.1, first 3.97896e-06 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-patch-bits.png'
plot 'cost-patch-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-patch-bits.svg'
replot
set output
