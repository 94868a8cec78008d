#!/bin/sh
# figures.sh: the paper's figures from sweeps of the scenes in data/
# (make figures).  usage: figures.sh SOFTDROP SRCDIR OUTDIR
set -e
sd=$1; src=$2; out=$3
mkdir -p "$out"
if ! command -v gnuplot >/dev/null 2>&1; then
  echo "make figures: gnuplot is not installed (apt-get install gnuplot-nox); no figures drawn"
  exit 0
fi
# a sweep exits 1 when a scene missed --tol (its row says so, status tol);
# anything else (bad input, a crash) stops the figures.  The known misses
# are the heights of soft solids with --young (S >~ 3) and a few
# axisymmetric ones, whose error estimate h(1) drives while the angles drawn
# keep their digits: their warnings go to sweeps.log, counted in one line
: >"$out/sweeps.log"
sweep() {
  rc=0
  "$sd" sweep "$@" 2>>"$out/sweeps.log" || rc=$?
  [ $rc -le 1 ] || { cat "$out/sweeps.log" >&2; echo "make figures: softdrop sweep $* failed (exit $rc)" >&2; exit 1; }
}
for S in 0.01 0.1 1 10; do
  "$sd" solve --scene "$src/fig2.scene" --softness $S --profile "$out/fig2_S$S.prof" >/dev/null
done
sweep --scene "$src/fig3.scene" --from 1e-8 --to 1e4 --points 49 --output "$out/fig3.tsv"
sweep --scene "$src/fig3.scene" --geometry axi --from 1e-8 --to 1e4 --points 49 --output "$out/fig3_axi.tsv"
sweep --scene "$src/fig4a.scene" --from 1e-8 --to 1e8 --points 33 --output "$out/fig4a.tsv"
sweep --scene "$src/fig4a.scene" --geometry axi --from 1e-8 --to 1e8 --points 33 --output "$out/fig4a_axi.tsv"
sweep --scene "$src/fig4b.scene" --from 1e-3 --to 1e2 --points 21 --output "$out/fig4b.tsv"
for Y in 60 90 120; do
  sweep --scene "$src/young.scene" --young $Y --from 1e-6 --to 1e4 --points 21 --output "$out/young$Y.tsv"
  sweep --scene "$src/young.scene" --young $Y --nonlinear --from 1e-6 --to 1e4 --points 11 --output "$out/young${Y}_nl.tsv"
done
# finite layers (Fourier method): the sweep over T, the half-space's one
# row (a one-point sweep at the scene's own softness), the ridge's profiles
sweep --scene "$src/films.scene" --vary thickness --from 1e-4 --to 1e2 --points 25 --output "$out/films.tsv"
sweep --scene "$src/films.scene" --vary softness --from 1 --points 1 --output "$out/films_half.tsv"
for T in 1e-3 1e-2 1e-1; do
  "$sd" solve --scene "$src/films.scene" --thickness $T --profile "$out/films_T$T.prof" >/dev/null
done
"$sd" solve --scene "$src/films.scene" --profile "$out/films_half.prof" >/dev/null
gnuplot -e "dir='$out'" "$src/figures.gp"
rows=$(cat "$out"/fig3*.tsv "$out"/fig4*.tsv "$out"/young*.tsv | grep -c -v '^geometry' || true)
missed=$(cat "$out"/fig3*.tsv "$out"/fig4*.tsv "$out"/young*.tsv | grep -c "$(printf '\t')tol$" || true)
frows=$(cat "$out"/films*.tsv | grep -c -v '^geometry' || true)
fok=$(cat "$out"/films*.tsv | grep -c "$(printf '\t')ok$" || true)
echo "make figures: wrote $out/fig2.png fig3.png fig4a.png fig4b.png young.png films.png ($missed of $rows rows with status tol: soft-end heights, see $out/sweeps.log; films: $fok of $frows rows ok)"
