# Drawn by `junction report`; redraw with: gnuplot charts/pairwise.gp (in the report folder)
set terminal svg size 1266,1266 dynamic enhanced font 'sans,11' background '#ffffff'
set encoding utf8
set output 'figures/pairwise.svg'
set palette defined (-1 '#f5c342', 0 '#3fc1d9', 1 '#1f4e9c', 2 '#dddddd')
set cbrange [-1:2]
unset colorbox
set size ratio -1
set xrange [-0.5:7.5]
set yrange [7.5:-0.5]
set xtics rotate by 90 right nomirror scale 0 font ',9'
set ytics nomirror scale 0 font ',9'
set xtics ('RADES' 0, 'BETACODE' 1, 'DESIM' 2, 'DERAND' 3, 'RBDE' 4, 'DCMAEA' 5, 'OBDE' 6, 'UMS-SHADE' 7) noenhanced
set ytics ('RADES' 0, 'BETACODE' 1, 'DESIM' 2, 'DERAND' 3, 'RBDE' 4, 'DCMAEA' 5, 'OBDE' 6, 'UMS-SHADE' 7) noenhanced
set multiplot layout 3,3
set title 'lattice:scenario=paper-1' noenhanced
plot 'charts/pairwise.dat' index 0 using 1:2:3 with image pixels notitle, '' index 0 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-2' noenhanced
plot 'charts/pairwise.dat' index 1 using 1:2:3 with image pixels notitle, '' index 1 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-3' noenhanced
plot 'charts/pairwise.dat' index 2 using 1:2:3 with image pixels notitle, '' index 2 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-4' noenhanced
plot 'charts/pairwise.dat' index 3 using 1:2:3 with image pixels notitle, '' index 3 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-5' noenhanced
plot 'charts/pairwise.dat' index 4 using 1:2:3 with image pixels notitle, '' index 4 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-6' noenhanced
plot 'charts/pairwise.dat' index 5 using 1:2:3 with image pixels notitle, '' index 5 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-7' noenhanced
plot 'charts/pairwise.dat' index 6 using 1:2:3 with image pixels notitle, '' index 6 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-8' noenhanced
plot 'charts/pairwise.dat' index 7 using 1:2:3 with image pixels notitle, '' index 7 using 1:2:4 with labels font ',12' notitle
set title 'lattice:scenario=paper-9' noenhanced
plot 'charts/pairwise.dat' index 8 using 1:2:3 with image pixels notitle, '' index 8 using 1:2:4 with labels font ',12' notitle
unset multiplot
