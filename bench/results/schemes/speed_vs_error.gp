# gnuplot script written by luxbound-bench-speed-vs-error; run it in this folder.
set terminal pngcairo size 1860,940 font 'DejaVu Sans,11'
set output 'speed_vs_error.png'
set datafile missing 'nan'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set offsets graph 0.03, graph 0.03, 0, 0
set xlabel 'wall time (s)'
set ylabel 'relative width / relative error'
set key off
set multiplot layout 2,3 title "luxbound solve: largest relative range width (solid) and true max relative error of the estimate (dashed) against wall time\nelement budgets 1000, 4000, 16000; at most 60 s per run (checked between rounds); target relative width 0.02" font ',13'
set title "Cornell box, direct only (reflectances 0)"
set autoscale y
plot 'speed_vs_error.dat' index 0 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' dt 1 notitle, \
     '' index 0 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#1f77b4' dt (6,4) notitle, \
     'speed_vs_error.dat' index 1 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#e377c2' dt 1 notitle, \
     '' index 1 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#e377c2' dt (6,4) notitle
set title "Cornell box, with interreflections"
set yrange [*:1.6]
plot 'speed_vs_error.dat' index 2 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' dt 1 notitle, \
     '' index 2 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#1f77b4' dt (6,4) notitle, \
     'speed_vs_error.dat' index 3 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#e377c2' dt 1 notitle, \
     '' index 3 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#e377c2' dt (6,4) notitle
set title "Demo office, direct only (reflectances 0)"
set autoscale y
set label 1 "every criterion met the target in round 0\ntrue error 0 at every point (dashed lines not drawable on log axes)" at graph 0.03, graph 0.1 left font ',10'
plot 'speed_vs_error.dat' index 4 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' dt 1 notitle, \
     'speed_vs_error.dat' index 5 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#e377c2' dt 1 notitle
unset label 1
set title "Demo office, with interreflections\n(error against the finest run, not exact)"
set yrange [*:1.6]
plot 'speed_vs_error.dat' index 6 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' dt 1 notitle, \
     '' index 6 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#1f77b4' dt (6,4) notitle, \
     'speed_vs_error.dat' index 7 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#e377c2' dt 1 notitle, \
     '' index 7 using 2:9 with linespoints lw 1.5 pt 6 ps 0.8 lc rgb '#e377c2' dt (6,4) notitle
set title "Hard case: wall luminaire meeting a black floor"
set autoscale y
set label 1 "every criterion met the target in round 0\ntrue error 0 at every point (dashed lines not drawable on log axes)" at graph 0.03, graph 0.1 left font ',10'
plot 'speed_vs_error.dat' index 8 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' dt 1 notitle, \
     'speed_vs_error.dat' index 9 using 2:7 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#e377c2' dt 1 notitle
unset label 1
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset grid
unset logscale
unset offsets
set xrange [0:1]
set yrange [0:1]
set key center center box spacing 1.4 font ',12'
plot NaN with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'exhaustive (guaranteed)', \
     NaN with linespoints lw 2 pt 7 lc rgb '#e377c2' title 'exhaustive-residual (guaranteed)', \
     NaN with linespoints lw 2 pt 7 lc rgb 'black' dt 1 title 'solid: largest relative width (upper-lower)/upper', \
     NaN with linespoints lw 1.5 pt 6 lc rgb 'black' dt (6,4) title 'dashed: true max relative error of the estimate', \
     NaN with lines lc rgb 'white' title '(coinciding lines: identical results)'
unset multiplot
