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
set label 1 'slab_robust f32 batch8' at first 1.1396, first 0.0229545 left font ',8'
set label 2 'slab_robust_accurate f32 batch8' at first 1.85655, first 0.028168 left font ',8'
set arrow from first 3.8512, first 0.0229545 to first 8.12431, first 0.028168 nohead lw 0.5 lc rgb '#aaaaaa'
set label 3 'slab f64 scalar' at first 6.23238, first 0.0187059 left font ',8'
set arrow from first 8.8713, first 0.0229545 to first 12.8417, first 0.0187059 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab_naive f64 scalar' at first 9.80094, first 0.0271688 left font ',8'
set arrow from first 8.9353, first 0.0229545 to first 9.63754, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'slab_naive f32 scalar' at first 12.986, first 0.353952 left font ',8'
set label 6 'slab f32 scalar' at first 13.0057, first 0.229545 left font ',8'
set label 7 'slab_robust f32 scalar' at first 15.058, first 0.0193939 left font ',8'
set arrow from first 13.728, first 0.0229545 to first 14.8069, first 0.0193939 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'slab_robust_accurate f32 scalar' at first 7.01799, first 0.0333395 left font ',8'
set arrow from first 14.558, first 0.0229545 to first 30.7109, first 0.0333395 nohead lw 0.5 lc rgb '#aaaaaa'
set label 9 'exact_filtered exact peer' at first 28.5551, first 0.0271688 left font ',8'
set arrow from first 26.033, first 0.0229545 to first 28.079, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 10 'slab_robust f64 scalar' at first 16.2216, first 0.0158043 left font ',8'
set arrow from first 27.226, first 0.0229545 to first 46.4702, first 0.0158043 nohead lw 0.5 lc rgb '#aaaaaa'
set label 11 'slab_robust_accurate f64 scalar' at first 31.521, first 0.0321568 left font ',8'
set arrow from first 28.737, first 0.0229545 to first 30.9955, first 0.0321568 nohead lw 0.5 lc rgb '#aaaaaa'
set label 12 'slab_robust_rcp_folded f32 scalar' at first 15.6096, first 0.0394604 left font ',8'
set arrow from first 33.941, first 0.0229545 to first 75.0515, first 0.0394604 nohead lw 0.5 lc rgb '#aaaaaa'
set label 13 'slab_robust_rcp f32 scalar' at first 18.7287, first 0.0133528 left font ',8'
set arrow from first 34.537, first 0.0229545 to first 64.7685, first 0.0133528 nohead lw 0.5 lc rgb '#aaaaaa'
set label 14 'slab_robust_rcp_narrow f32 scalar' at first 39.7871, first 1.21166 left font ',8'
set label 15 'slab_robust_rcp_narrow f64 scalar' at first 93.1272, first 0.0271688 left font ',8'
set arrow from first 84.902, first 0.0229545 to first 91.5746, first 0.0271688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 16 'slab_robust_rcp f64 scalar' at first 109.721, first 0.0229545 left font ',8'
set label 17 'slab_robust_rcp_folded f64 scalar' at first 47.0895, first 0.0187059 left font ',8'
set arrow from first 102.39, first 0.0229545 to first 226.408, first 0.0187059 nohead lw 0.5 lc rgb '#aaaaaa'
set label 18 'exact_unfiltered exact peer' at first 1513.58, first 0.0229545 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-bits.png'
plot 'cost-box-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-bits.svg'
replot
set output
