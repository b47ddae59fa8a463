# made by isect table cost
set logscale xy
set grid
set key top right opaque box
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 4e-05)'
set title 'sphere: what accuracy costs in time (filled: Pareto frontier)'
set lmargin at screen 0.08
set rmargin at screen 0.98
set bmargin at screen 0.08
set tmargin at screen 0.93
set xrange [1:39810.7]
set yrange [1e-05:100]
set label 1 'stable f32 batch8' at first 2.15142, first 6.44157 left font ',8'
set label 2 'stable_accurate f32 batch8' at first 6.22567, first 0.000399762 left font ',8'
set label 3 'algebraic f32 scalar' at first 4.69736, first 11.5525 left font ',8'
set arrow from first 7.5214, first 8.07456 to first 12.2474, first 11.5525 nohead lw 0.5 lc rgb '#aaaaaa'
set label 4 'geometric f32 scalar' at first 4.7369, first 15.5019 left font ',8'
set arrow from first 7.5847, first 8.06725 to first 12.3505, first 15.5019 nohead lw 0.5 lc rgb '#aaaaaa'
set label 5 'algebraic f64 scalar' at first 2.85245, first 0.0173488 left font ',8'
set label 6 'geometric f64 scalar' at first 5.05547, first 0.0248213 left font ',8'
set arrow from first 8.0948, first 0.0173488 to first 13.1811, first 0.0248213 nohead lw 0.5 lc rgb '#aaaaaa'
set label 7 'stable f32 scalar' at first 11.3308, first 6.44157 left font ',8'
set label 8 'stable f64 scalar' at first 12.5604, first 0.0142533 left font ',8'
set label 9 'stable_accurate f32 scalar' at first 24.9156, first 0.000399762 left font ',8'
set label 10 'exact_filtered exact peer' at first 11.459, first 3.99762e-05 left font ',8'
set label 11 'stable_accurate f64 scalar' at first 64.4745, first 3.99762e-05 left font ',8'
set label 12 'exact_unfiltered exact peer' at first 4783.82, first 3.99762e-05 left font ',8'
set terminal pngcairo noenhanced size 1400,900 font ',10'
set output 'cost-sphere-bits.png'
plot 'cost-sphere-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle
set terminal svg noenhanced size 1400,900 dynamic font ',10'
set output 'cost-sphere-bits.svg'
replot
set output
