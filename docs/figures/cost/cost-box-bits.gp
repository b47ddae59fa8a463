# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 0.023)'
set title 'box: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [0.01:100]
set label 1 'slab_robust f32 batch8' at first 1.123, first 0.0229545 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.83529, first 0.028168 left font ',8'
set arrow from first 3.8071, first 0.0229545 to first 8.03128, first 0.028168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.11007, first 0.0187059 left font ',8'
set arrow from first 8.6972, first 0.0229545 to first 12.5897, first 0.0187059 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 9.60164, first 0.0271688 left font ',8'
set arrow from first 8.7536, first 0.0229545 to first 9.44156, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab f32 scalar' at first 12.6349, first 0.229545 left font ',8'
set label 6 'slab_naive f32 scalar' at first 12.6514, first 0.353952 left font ',8'
set label 7 'slab_robust f32 scalar' at first 14.6104, first 0.0193939 left font ',8'
set arrow from first 13.32, first 0.0229545 to first 14.3668, first 0.0193939 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'slab_robust_accurate f32 scalar' at first 6.8054, first 0.0333395 left font ',8'
set arrow from first 14.117, first 0.0229545 to first 29.7806, first 0.0333395 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'exact_filtered exact peer' at first 28.7459, first 0.0271688 left font ',8'
set arrow from first 26.207, first 0.0229545 to first 28.2667, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust f64 scalar' at first 15.661, first 0.0158043 left font ',8'
set arrow from first 26.285, first 0.0229545 to first 44.864, first 0.0158043 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'slab_robust_accurate f64 scalar' at first 30.9397, first 0.0321568 left font ',8'
set arrow from first 28.207, first 0.0229545 to first 30.4238, first 0.0321568 nohead lw 0.5 lc rgb '#aaaaaa'
set label 12 'slab_robust_rcp_folded f32 scalar' at first 15.1731, first 0.0394604 left font ',8'
set arrow from first 32.992, first 0.0229545 to first 72.9531, first 0.0394604 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'slab_robust_rcp f32 scalar' at first 18.0806, first 0.0133528 left font ',8'
set arrow from first 33.342, first 0.0229545 to first 62.5275, first 0.0133528 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'slab_robust_rcp_narrow f32 scalar' at first 38.2153, first 1.21166 left font ',8'
set label 15 'slab_robust_rcp_narrow f64 scalar' at first 91.8175, first 0.0193939 left font ',8'
set arrow from first 83.708, first 0.0229545 to first 90.2868, first 0.0193939 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'slab_robust_rcp f64 scalar' at first 107.834, first 0.0229545 left font ',8'
set label 17 'slab_robust_rcp_folded f64 scalar' at first 110.938, first 0.0271688 left font ',8'
set arrow from first 101.14, first 0.0229545 to first 109.089, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'exact_unfiltered exact peer' at first 1502.72, first 0.0229545 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-bits.png'
plot 'cost-box-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-bits.svg'
replot
set output
