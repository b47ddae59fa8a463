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
set label 1 'bilinear f32 batch8' at first 6.51973, first 0.822881 left font ',8'
set label 2 'nearest f32 scalar' at first 3.71755, first 12.0907 left font ',8'
set label 3 'nearest f64 scalar' at first 6.96979, first 19.1538 left font ',8'
set arrow from first 11.674, first 12.0852 to first 19.9576, first 19.1538 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'two_triangles f32 scalar' at first 40.5737, first 11.6566 left font ',8'
set label 5 'two_triangles f64 scalar' at first 18.52, first 7.11717 left font ',8'
set arrow from first 36.839, first 11.28 to first 74.7934, first 7.11717 nohead lw 0.5 lc rgb '#aaaaaa'
set label 6 'reshetov f32 scalar' at first 43.1567, first 0.971121 left font ',8'
set label 7 'bilinear f32 scalar' at first 23.1766, first 0.519203 left font ',8'
set arrow from first 39.948, first 0.822881 to first 70.2795, first 0.519203 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'reshetov f64 scalar' at first 44.972, first 0.00592602 left font ',8'
set label 9 'bilinear f64 scalar' at first 50.645, first 3.97896e-05 left font ',8'
set label 10 'exact_filtered exact peer' at first 68.8491, first 3.97896e-06 left font ',8'
set label 11 'exact_unfiltered exact peer' at first 21551.5, first 3.97896e-06 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-patch-bits.png'
plot 'cost-patch-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-patch-bits.svg'
replot
set output
