# Drawn by `junction report`; redraw with: gnuplot charts/convergence-5.gp (in the report folder)
set terminal svg size 820,480 dynamic enhanced font 'sans,11' background '#ffffff'
set encoding utf8
set output 'figures/convergence-5.svg'
set title 'lattice:scenario=paper-5' noenhanced
set xlabel 'evaluations'
set ylabel 'best-so-far cost (median, IQR band)'
set grid
set key outside right top noenhanced
set style fill transparent solid 0.15 noborder
plot 'charts/convergence-5.dat' index 0 using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, 'charts/convergence-5.dat' index 1 using 1:3:4 with filledcurves lc rgb '#ff7f0e' notitle, 'charts/convergence-5.dat' index 2 using 1:3:4 with filledcurves lc rgb '#2ca02c' notitle, 'charts/convergence-5.dat' index 3 using 1:3:4 with filledcurves lc rgb '#d62728' notitle, 'charts/convergence-5.dat' index 4 using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, 'charts/convergence-5.dat' index 5 using 1:3:4 with filledcurves lc rgb '#8c564b' notitle, 'charts/convergence-5.dat' index 6 using 1:3:4 with filledcurves lc rgb '#e377c2' notitle, 'charts/convergence-5.dat' index 7 using 1:3:4 with filledcurves lc rgb '#7f7f7f' notitle, '' index 0 using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'RADES', '' index 1 using 1:2 with lines lw 2 lc rgb '#ff7f0e' title 'BETACODE', '' index 2 using 1:2 with lines lw 2 lc rgb '#2ca02c' title 'DESIM', '' index 3 using 1:2 with lines lw 2 lc rgb '#d62728' title 'DERAND', '' index 4 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'RBDE', '' index 5 using 1:2 with lines lw 2 lc rgb '#8c564b' title 'DCMAEA', '' index 6 using 1:2 with lines lw 2 lc rgb '#e377c2' title 'OBDE', '' index 7 using 1:2 with lines lw 2 lc rgb '#7f7f7f' title 'UMS-SHADE'
