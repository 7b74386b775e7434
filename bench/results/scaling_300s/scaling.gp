# gnuplot script written by luxbound-bench-scaling; run it in this folder.
set terminal pngcairo size 1200,700 font 'DejaVu Sans,11'
set output 'scaling.png'
set logscale x
set xlabel 'seconds (2 threads)'
set ylabel 'worst work-plane width / upper bound'
set yrange [0:1.05]
set key outside right
set title 'Furnished offices: worst relative width against time'
plot 'scaling.dat' index 0 with linespoints dt 1 title '762 polygons', \
     'scaling.dat' index 1 with linespoints dt 1 title '11115 polygons', \
     'scaling.dat' index 2 with linespoints dt 1 title '99987 polygons'
