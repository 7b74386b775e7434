# gnuplot script written by luxbound-bench-scaling; run it in this folder.
set terminal pngcairo size 1200,700 font 'DejaVu Sans,11'
set output 'scaling.png'
set logscale x
set xlabel 'seconds (2 threads)'
set ylabel 'worst work-plane width / upper bound'
set yrange [0:1.05]
set key outside right
set title 'Furnished offices: worst relative width against time'
plot 'scaling.dat' index 0 with linespoints dt 1 title '27 polygons', \
     'scaling.dat' index 1 with linespoints dt 3 title '27 polygons, BVH only', \
     'scaling.dat' index 2 with linespoints dt 2 title '27 polygons, every one', \
     'scaling.dat' index 3 with linespoints dt 1 title '90 polygons', \
     'scaling.dat' index 4 with linespoints dt 3 title '90 polygons, BVH only', \
     'scaling.dat' index 5 with linespoints dt 2 title '90 polygons, every one', \
     'scaling.dat' index 6 with linespoints dt 1 title '342 polygons', \
     'scaling.dat' index 7 with linespoints dt 3 title '342 polygons, BVH only', \
     'scaling.dat' index 8 with linespoints dt 2 title '342 polygons, every one', \
     'scaling.dat' index 9 with linespoints dt 1 title '762 polygons', \
     'scaling.dat' index 10 with linespoints dt 3 title '762 polygons, BVH only', \
     'scaling.dat' index 11 with linespoints dt 2 title '762 polygons, every one', \
     'scaling.dat' index 12 with linespoints dt 1 title '3030 polygons', \
     'scaling.dat' index 13 with linespoints dt 1 title '11115 polygons', \
     'scaling.dat' index 14 with linespoints dt 1 title '99987 polygons'
