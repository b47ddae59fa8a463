# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 4.8e-05)'
set title 'patch: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:398107]
set yrange [1e-05:10]
set label 1 'bilinear f32 batch8' at first 6.39953, first 0.122558 left font ',8'
set label 2 'nearest f64 scalar' at first 3.50383, first 0.345194 left font ',8'
set label 3 'nearest f32 scalar' at first 13.5238, first 0.345079 left font ',8'
set label 4 'two_triangles f32 scalar' at first 39.5206, first 0.077384 left font ',8'
set label 5 'two_triangles f64 scalar' at first 41.497, first 0.041579 left font ',8'
set label 6 'reshetov f32 scalar' at first 11.3468, first 0.035189 left font ',8'
set label 7 'bilinear f32 scalar' at first 43.2877, first 0.122558 left font ',8'
set label 8 'reshetov f64 scalar' at first 45.0727, first 0.000482 left font ',8'
set label 9 'bilinear f64 scalar' at first 48.3787, first 0.001045 left font ',8'
set label 10 'exact_filtered exact peer' at first 71.074, first 4.82e-05 left font ',8'
set label 11 'exact_unfiltered exact peer' at first 21710.4, first 4.82e-05 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-patch-error.png'
plot 'cost-patch-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-patch-error.svg'
replot
set output
