# made by isect table cost
set logscale xy
set grid
set key top right
set format y '%.0e'
set xlabel 'ns per (ray, shape) pair (log)'
set ylabel 'mean bits of error (log; 0 drawn at 0.00028)'
set title 'triangle: what accuracy costs in time (filled: Pareto frontier)'
set offsets graph 0.05, graph 0.3, graph 0.1, graph 0.1
set terminal pngcairo noenhanced size 1200,800 font ',10'
set output 'cost-triangle-bits.png'
plot 'cost-triangle-bits.dat' index 0 using 1:($3==0?$2:1/0) with points pt 6 ps 1.2 lc rgb '#777777' title 'dominated', \
     '' index 0 using 1:($3==1?$2:1/0) with points pt 7 ps 1.4 lc rgb '#c0392b' title 'Pareto frontier', \
     '' index 1 using 1:2 with steps lw 1.5 lc rgb '#c0392b' notitle, \
     '' index 0 using 1:2:4 with labels font ',7' offset char 0.5,0.6 left rotate by 20 notitle
set terminal svg noenhanced size 1200,800 dynamic font ',10'
set output 'cost-triangle-bits.svg'
replot
set output
