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
set label 1 'slab_robust f32 batch8' at first 1.17482, first 0.0229545 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.91358, first 0.028168 left font ',8'
set arrow from first 3.9695, first 0.0229545 to first 8.37387, first 0.028168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.36958, first 0.0187059 left font ',8'
set arrow from first 9.0666, first 0.0229545 to first 13.1244, first 0.0187059 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 10.0486, first 0.0271688 left font ',8'
set arrow from first 9.1611, first 0.0229545 to first 9.88109, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab f32 scalar' at first 13.2053, first 0.229545 left font ',8'
set label 6 'slab_naive f32 scalar' at first 13.315, first 0.353952 left font ',8'
set label 7 'slab_robust f32 scalar' at first 15.4419, first 0.0193939 left font ',8'
set arrow from first 14.078, first 0.0229545 to first 15.1844, first 0.0193939 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'slab_robust_accurate f32 scalar' at first 7.21371, first 0.0333395 left font ',8'
set arrow from first 14.964, first 0.0229545 to first 31.5674, first 0.0333395 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'exact_filtered exact peer' at first 29.4633, first 0.0271688 left font ',8'
set arrow from first 26.861, first 0.0229545 to first 28.9721, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust f64 scalar' at first 16.6262, first 0.0158043 left font ',8'
set arrow from first 27.905, first 0.0229545 to first 47.6291, first 0.0158043 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'slab_robust_accurate f64 scalar' at first 32.9678, first 0.0321568 left font ',8'
set arrow from first 30.056, first 0.0229545 to first 32.4182, first 0.0321568 nohead lw 0.5 lc rgb '#aaaaaa'
set label 12 'slab_robust_rcp f32 scalar' at first 16.5943, first 0.0394604 left font ',8'
set arrow from first 30.601, first 0.0229545 to first 57.3872, first 0.0394604 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'slab_robust_rcp_folded f32 scalar' at first 14.4575, first 0.0133528 left font ',8'
set arrow from first 31.436, first 0.0229545 to first 69.5124, first 0.0133528 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'slab_robust_rcp_narrow f32 scalar' at first 36.446, first 1.21166 left font ',8'
set label 15 'slab_robust_rcp_narrow f64 scalar' at first 96.8599, first 0.0271688 left font ',8'
set arrow from first 88.305, first 0.0229545 to first 95.2451, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'slab_robust_rcp f64 scalar' at first 115.03, first 0.0229545 left font ',8'
set label 17 'slab_robust_rcp_folded f64 scalar' at first 48.9383, first 0.0187059 left font ',8'
set arrow from first 106.41, first 0.0229545 to first 235.298, first 0.0187059 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'exact_unfiltered exact peer' at first 1554.61, first 0.0229545 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-bits.png'
plot 'cost-box-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-bits.svg'
replot
set output
