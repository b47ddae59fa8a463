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
set yrange [0.01:10]
set label 1 'slab_robust f32 batch8' at first 1.19126, first 0.0229545 left font ',8'
set label 2 'slab f64 scalar' at first 4.14594, first 0.0229545 left font ',8'
set label 3 'slab_naive f64 scalar' at first 5.8802, first 0.026763 left font ',8'
set arrow from first 9.6396, first 0.0229545 to first 16.0704, first 0.026763 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'slab f32 scalar' at first 13.4609, first 0.229545 left font ',8'
set label 5 'slab_naive f32 scalar' at first 13.6167, first 0.353952 left font ',8'
set label 6 'slab_robust f32 scalar' at first 8.53028, first 0.019688 left font ',8'
set arrow from first 14.317, first 0.0229545 to first 24.4367, first 0.019688 nohead lw 0.5 lc rgb '#aaaaaa'
set label 7 'slab_robust f64 scalar' at first 16.7269, first 0.026763 left font ',8'
set arrow from first 28.074, first 0.0229545 to first 47.9176, first 0.026763 nohead lw 0.5 lc rgb '#aaaaaa'
set label 8 'exact_filtered exact peer' at first 61.2201, first 0.0229545 left font ',8'
set label 9 'exact_unfiltered exact peer' at first 1915.37, first 0.0229545 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-box-bits.png'
plot 'cost-box-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-box-bits.svg'
replot
set output
