# speed.gp: error against wall time from bench/speed.tsv (make bench)
# usage: gnuplot -e "tsv='bench/speed.tsv'; out='bench/speed.png'" bench/speed.gp
set terminal pngcairo size 1200,900 font ",10"
set output out
set datafile separator "\t"
set logscale xy
set format y "1e%T"
set format x "1e%T"
set xlabel "wall time of one solve [s]"
set ylabel "error (max of rel. h(1), theta_SL in rad)"
set key bottom left
set multiplot layout 2,2 title "softdrop: speed against error, c = 0.1, S = 1e-3"
do for [a in "0 0.001 1e-05 1e-07"] {
  set title sprintf("A = %s", a)
  plot tsv using (strcol(1) eq "bie" && strcol(2) eq a && strcol(3) eq "0.001" ? $5 : 1/0):($9 > 1e-16 ? $9 : 1e-16) with linespoints pt 7 title "real space (BIE)", \
       tsv using (strcol(1) eq "fft" && strcol(2) eq a && strcol(3) eq "0.001" ? $5 : 1/0):($9 > 1e-16 ? $9 : 1e-16) with points pt 5 title "FFT, far field subtracted (three periods)", \
       tsv using (strcol(1) eq "fft_plain" && strcol(2) eq a && strcol(3) eq "0.001" ? $5 : 1/0):($9 > 1e-16 ? $9 : 1e-16) with points pt 9 ps 1.5 title "FFT, plain (paper)"
}
unset multiplot
