# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 2.6e-07)'
set title 'box: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [1e-07:100]
set label 1 'slab_robust f32 batch8' at first 1.12077, first 2.57515e-07 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.83052, first 4.08134e-07 left font ',8'
set arrow from first 3.7972, first 2.57515e-07 to first 8.0104, first 4.08134e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.04319, first 1.62481e-07 left font ',8'
set arrow from first 8.602, first 2.57515e-07 to first 12.4519, first 1.62481e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 9.54471, first 3.76278e-07 left font ',8'
set arrow from first 8.7017, first 2.57515e-07 to first 9.38558, first 3.76278e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab_naive f32 scalar' at first 12.6163, first 0.353264 left font ',8'
set label 6 'slab f32 scalar' at first 12.6295, first 0.22798 left font ',8'
set label 7 'slab_robust f32 scalar' at first 14.7212, first 1.76237e-07 left font ',8'
set arrow from first 13.421, first 2.57515e-07 to first 14.4758, first 1.76237e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'slab_robust_accurate f32 scalar' at first 6.94038, first 5.9636e-07 left font ',8'
set arrow from first 14.397, first 2.57515e-07 to first 30.3712, first 5.9636e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'exact_filtered exact peer' at first 28.4629, first 3.76278e-07 left font ',8'
set arrow from first 25.949, first 2.57515e-07 to first 27.9884, first 3.76278e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust f64 scalar' at first 29.279, first 1.20612e-07 left font ',8'
set arrow from first 26.693, first 2.57515e-07 to first 28.7909, first 1.20612e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'slab_robust_accurate f64 scalar' at first 31.5495, first 5.49812e-07 left font ',8'
set arrow from first 28.763, first 2.57515e-07 to first 31.0235, first 5.49812e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 12 'slab_robust_rcp_folded f32 scalar' at first 6.4251, first 2.57515e-06 left font ',8'
set label 13 'slab_robust_rcp f32 scalar' at first 18.2704, first 4.08134e-06 left font ',8'
set arrow from first 33.692, first 2.57515e-06 to first 63.1839, first 4.08134e-06 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'slab_robust_rcp_narrow f32 scalar' at first 38.3293, first 1.21259 left font ',8'
set label 15 'slab_robust_rcp_narrow f64 scalar' at first 90.2282, first 2.57515e-06 left font ',8'
set label 16 'slab_robust_rcp f64 scalar' at first 108.807, first 2.57515e-07 left font ',8'
set label 17 'slab_robust_rcp_folded f64 scalar' at first 111.07, first 3.76278e-07 left font ',8'
set arrow from first 101.26, first 2.57515e-07 to first 109.218, first 3.76278e-07 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'exact_unfiltered exact peer' at first 1498.12, first 2.57515e-07 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-bits.png'
plot 'cost-box-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-bits.svg'
replot
set output
