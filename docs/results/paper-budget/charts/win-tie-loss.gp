# Drawn by `junction report`; redraw with: gnuplot charts/win-tie-loss.gp (in the report folder)
set terminal svg size 880,420 dynamic enhanced font 'sans,11' background '#ffffff'
set encoding utf8
set output 'figures/win-tie-loss.svg'
set style data histograms
set style histogram clustered gap 1
set style fill solid 1.0 border rgb '#333333'
set boxwidth 0.9
set ylabel 'pairwise comparisons over all problems'
set yrange [0:*]
set offsets 0, 0, graph 0.08, 0
set grid ytics
set key outside top center horizontal noenhanced
set xtics rotate by -30 nomirror
set xtics ('UMS-SHADE' 0, 'RBDE' 1, 'DESIM' 2, 'BETACODE' 3, 'RADES' 4, 'DERAND' 5, 'OBDE' 6, 'DCMAEA' 7) noenhanced
plot 'charts/win-tie-loss.dat' using 2 title 'better (+)' lc rgb '#1f4e9c', '' using 3 title 'similar (=)' lc rgb '#3fc1d9', '' using 4 title 'worse (-)' lc rgb '#f5c342'
