set terminal pngcairo size 1000,600
set output 'measures-response.png'
set logscale y
set format y '10^{%L}'
set xrange [0:40]
set xlabel 'step k after the step-down'
set ylabel '|dT_k / h|  (time per unit height)'
set title 'Step-time response to a step-down of h = 1e-4 (pdw measure)'
set key top right
plot 'measures-response.dat' index 0 with linespoints pt 7 ps 0.5 title 'rimless-wheel (exact step-down), GSN 19.7', 'measures-response.dat' index 1 with linespoints pt 7 ps 0.5 title 'rimless-wheel (slope step), GSN 16.4', 'measures-response.dat' index 2 with linespoints pt 7 ps 0.5 title 'compass-gait, GSN 9.99', 'measures-response.dat' index 3 with linespoints pt 7 ps 0.5 title 'hsu-chen-kneed, GSN 7.76', 'measures-response.dat' index 4 with linespoints pt 7 ps 0.5 title 'evolved-stability-rest-slope0.12, GSN 44.5'
