# figures.gp: draws the figures from the tables written by figures.sh
# sweep table columns: 2 softness, 10 theta, 11 theta_sl, 12 theta_sv,
# 13 theta_s (180 - theta_s = theta_sl + theta_sv), 14 epsilon, 16 h1,
# 29-32 dF_el dF_S dF_gamma dF_total (with --fixed-volume); a table with
# a finite thickness has it as column 10, the rest one column on (films.tsv:
# 10 thickness, 12 theta_sl, 13 theta_sv, 17 h1)
set terminal pngcairo size 1000,700 font ",11" noenhanced
set datafile separator "\t"
set datafile missing "-"
S = "0.01 0.1 1 10"

set output dir."/fig2.png"
set multiplot layout 2,1 title "Fig. 2: drop (H) and solid (h) shapes, c = 0.3, A = 0"
set xlabel "x / R"; set ylabel "height / R"
set xrange [0:2]
set key top right
plot for [s in S] sprintf("%s/fig2_S%s.prof", dir, s) using 1:2 with lines lw 2 title sprintf("solid, S = %s", s), \
     for [s in S] sprintf("%s/fig2_S%s.prof", dir, s) using 1:($4) with lines dt 2 title sprintf("drop, S = %s", s)
set title "zoom near the contact line, vertical scale x40"
set xrange [0.9:1.1]; set ylabel "40 h / R"
plot for [s in S] sprintf("%s/fig2_S%s.prof", dir, s) using 1:(40*$2) with lines lw 2 title sprintf("S = %s", s)
unset multiplot
unset title; set autoscale x

set output dir."/fig3.png"
set logscale x; set format x "1e%T"
set xlabel "softness S = gamma/(E R)"; set ylabel "degrees"
set title "Fig. 3: double transition, c = 0.1, A = 1e-5 (points 2D, lines axisymmetric)"
set key at graph 0.98, graph 0.88 right top
plot dir."/fig3.tsv" using 2:(180-$13) skip 1 with points pt 7 ps 0.7 lc 1 title "pi - theta_S = theta_SL + theta_SV, 2D (cusp: half formed at gamma_s/(E a) = S/(c A) = 2.2)", \
     dir."/fig3.tsv" using 2:14 skip 1 with points pt 5 ps 0.7 lc 2 title "epsilon, 2D (rotation: half done at gamma_s/(E R) = S/c = 0.34)", \
     dir."/fig3.tsv" using 2:(90-$10) skip 1 with points pt 9 ps 0.7 lc 3 title "90 - theta, 2D", \
     dir."/fig3_axi.tsv" using 2:(180-$13) skip 1 with lines lw 2 lc 1 title "pi - theta_S, axisymmetric", \
     dir."/fig3_axi.tsv" using 2:14 skip 1 with lines lw 2 lc 2 title "epsilon, axisymmetric", \
     dir."/fig3_axi.tsv" using 2:(90-$10) skip 1 with lines lw 2 lc 3 title "90 - theta, axisymmetric"

set key default
set output dir."/fig4a.png"
set logscale xy; set format y "1e%T"
set ylabel "h(1) / R"
set title "Fig. 4a: contact-line elevation, c = 0.1, A = 0"
# the soft branch (the lens's leading elastic correction, doc/model.md):
# 2D  S h(1) -> sin(theta) ((4c^2/(9pi)) (ln S + ln(3/(2c))) - (2c^2/(3pi)) C),
#     C = Int_0^inf (phi(q) cos q - phi(0) 1{q<1})/q dq = 0.2913530081, phi = fh/q^2;
# axi S h(1) -> sin(theta) (-(2c^2/3)) Int (J0 - 2 J1/q) J0/q^2 dq = sin(theta) 9.4314040e-4;
# sin(theta) of the floating lens at c = 0.1: 0.9987737587
cc = 0.1; st = 0.9987737587
soft2d(x) = st*((4*cc**2/(9*pi))*(log(x) + log(3/(2*cc))) - (2*cc**2/(3*pi))*0.2913530081)/x
softaxi(x) = st*9.4314040e-4/x
set xrange [1e-8:1e8]
plot dir."/fig4a.tsv" using 2:16 skip 1 with linespoints pt 7 ps 0.6 title "h(1), 2D", \
     dir."/fig4a_axi.tsv" using 2:16 skip 1 with linespoints pt 5 ps 0.6 title "h(1), axisymmetric", \
     (x > 10 ? soft2d(x) : 1/0) with lines dt 2 lw 2 lc 1 title "2D soft branch (4c^2 sin/(9 pi)) (ln S + ...)/S", \
     (x > 10 ? softaxi(x) : 1/0) with lines dt 2 lw 2 lc 2 title "axisymmetric soft branch 9.43e-4 sin/S"
set xrange [*:*]

set output dir."/fig4b.png"
unset logscale y; set format y "%g"
set xlabel "S0 = gamma/(E R0)"; set ylabel "energy / (gamma R0), relative to the rigid drop"
set title "Fig. 4b: energies at fixed volume, c = 0.5"
set key bottom left
plot dir."/fig4b.tsv" using 2:29 skip 1 with linespoints pt 7 ps 0.6 title "F_el", \
     dir."/fig4b.tsv" using 2:30 skip 1 with linespoints pt 5 ps 0.6 title "F_S", \
     dir."/fig4b.tsv" using 2:31 skip 1 with linespoints pt 9 ps 0.6 title "F_gamma", \
     dir."/fig4b.tsv" using 2:32 skip 1 with linespoints pt 13 ps 0.8 lw 2 title "total"

set output dir."/young.png"
unset logscale y; set format y "%g"
set logscale x; set format x "1e%T"
set xlabel "softness S = gamma/(E R)"; set ylabel "theta (degrees)"
set title "theta against S for Young's angles 60, 90, 120 deg, c = 0.5, A = 1e-4 (lines linear, points --nonlinear)"
set key outside right
Y = "60 90 120"
plot for [i=1:3] sprintf("%s/young%s.tsv", dir, word(Y, i)) using 2:10 skip 1 with lines lw 2 lc i title sprintf("theta_Y = %s, linear", word(Y, i)), \
     for [i=1:3] sprintf("%s/young%s_nl.tsv", dir, word(Y, i)) using 2:10 skip 1 with points pt 7 ps 0.8 lc i title sprintf("theta_Y = %s, nonlinear", word(Y, i))

# finite layers: theta_SL, theta_SV and h(1) against T (S = 1, c = 0.1,
# A = 1e-3, --method fft), the half-space's values as lines, and the ridge
# h/h(1) near the contact line for three thicknesses and the half-space
set output dir."/films.png"
set terminal pngcairo size 1000,1050 font ",11" noenhanced
stats dir."/films_half.tsv" using 11 skip 1 nooutput name "SL"
stats dir."/films_half.tsv" using 12 skip 1 nooutput name "SV"
stats dir."/films_half.tsv" using 16 skip 1 nooutput name "H1"
set multiplot layout 3,1 title "Finite layer on a rigid base: S = 1, c = 0.1, A = 1e-3 (Fourier method, --tol 3e-7)"
unset title
set key inside
set logscale x; set format x "1e%T"; unset logscale y; set format y "%g"
set xrange [1e-4:1e2]; set yrange [0:6.5]
set xlabel "layer thickness T / R"; set ylabel "degrees"
set key center right
plot dir."/films.tsv" using 10:12 skip 1 with linespoints pt 7 ps 0.7 lc 1 title "theta_SL (wet side)", \
     dir."/films.tsv" using 10:13 skip 1 with linespoints pt 5 ps 0.7 lc 2 title "theta_SV (dry side)", \
     SL_max with lines dt 2 lw 2 lc 1 title sprintf("theta_SL, half-space (%.4f)", SL_max), \
     SV_max with lines dt 2 lw 2 lc 2 title sprintf("theta_SV, half-space (%.4f)", SV_max)
set logscale y; set format y "1e%T"; set ylabel "h(1) / R"; set autoscale y
set key bottom right
plot dir."/films.tsv" using 10:17 skip 1 with linespoints pt 7 ps 0.7 lc 3 title "h(1), contact-line elevation", \
     H1_max with lines dt 2 lw 2 lc 3 title sprintf("h(1), half-space (%.3e)", H1_max)
unset logscale; set format x "%g"; set format y "%g"
set xrange [0.9:1.2]; set yrange [-0.6:1.1]
set xlabel "x / R"; set ylabel "h(x) / h(1)"
set key top right
TT = "1e-3 1e-2 1e-1"
# h(1) of each profile: its row at x = 1
do for [i=1:3] {
  stats sprintf("%s/films_T%s.prof", dir, word(TT, i)) using ($1 == 1.0 ? $2 : 1/0) nooutput name sprintf("R%d", i)
}
H1_of(i) = i == 1 ? R1_max : (i == 2 ? R2_max : R3_max)
plot for [i=1:3] sprintf("%s/films_T%s.prof", dir, word(TT, i)) using 1:($2/H1_of(i)) with lines lw 2 lc i title sprintf("ridge, T = %s", word(TT, i)), \
     dir."/films_half.prof" using 1:($2/H1_max) with lines lw 2 lc 4 dt 2 title "ridge, half-space"
unset multiplot
