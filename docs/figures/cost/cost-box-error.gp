# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'false-miss + false-hit rate (log; 0 drawn at 0.0039)'
set title 'box: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [0.001:1]
set label 1 'slab_robust f32 batch8' at first 1.123, first 0.0039462 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.83529, first 0.00460093 left font ',8'
set arrow from first 3.8071, first 0.0039462 to first 8.03128, first 0.00460093 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.11007, first 0.00338464 left font ',8'
set arrow from first 8.6972, first 0.0039462 to first 12.5897, first 0.00338464 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 9.60164, first 0.00447797 left font ',8'
set arrow from first 8.7536, first 0.0039462 to first 9.44156, first 0.00447797 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab f32 scalar' at first 12.6349, first 0.039462 left font ',8'
set label 6 'slab_naive f32 scalar' at first 3.9128, first 0.040409 left font ',8'
set label 7 'slab_robust f32 scalar' at first 14.6104, first 0.00347758 left font ',8'
set arrow from first 13.32, first 0.0039462 to first 14.3668, first 0.00347758 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'slab_robust_accurate f32 scalar' at first 6.8054, first 0.00522093 left font ',8'
set arrow from first 14.117, first 0.0039462 to first 29.7806, first 0.00522093 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'exact_filtered exact peer' at first 28.7459, first 0.00447797 left font ',8'
set arrow from first 26.207, first 0.0039462 to first 28.2667, first 0.00447797 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust f64 scalar' at first 15.661, first 0.00298271 left font ',8'
set arrow from first 26.285, first 0.0039462 to first 44.864, first 0.00298271 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'slab_robust_accurate f64 scalar' at first 30.9397, first 0.0050814 left font ',8'
set arrow from first 28.207, first 0.0039462 to first 30.4238, first 0.0050814 nohead lw 0.5 lc rgb '#aaaaaa'
set label 12 'slab_robust_rcp_folded f32 scalar' at first 15.1731, first 0.00592447 left font ',8'
set arrow from first 32.992, first 0.0039462 to first 72.9531, first 0.00592447 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'slab_robust_rcp f32 scalar' at first 18.0806, first 0.0026285 left font ',8'
set arrow from first 33.342, first 0.0039462 to first 62.5275, first 0.0026285 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'slab_robust_rcp_narrow f32 scalar' at first 38.2153, first 0.06536 left font ',8'
set label 15 'slab_robust_rcp_narrow f64 scalar' at first 91.8175, first 0.00347758 left font ',8'
set arrow from first 83.708, first 0.0039462 to first 90.2868, first 0.00347758 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'slab_robust_rcp f64 scalar' at first 107.834, first 0.0039462 left font ',8'
set label 17 'slab_robust_rcp_folded f64 scalar' at first 110.938, first 0.00447797 left font ',8'
set arrow from first 101.14, first 0.0039462 to first 109.089, first 0.00447797 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'exact_unfiltered exact peer' at first 1502.72, first 0.0039462 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-error.png'
plot 'cost-box-error.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-error.svg'
replot
set output
