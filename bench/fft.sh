#!/bin/sh
# fft.sh: softdrop's Fourier reference against bench/fftbase on the same
# grids, paired whole-process runs (make bench; README "Speed against
# error").  usage: fft.sh SOFTDROP FFTBASE [PAIRS]; writes the table on
# stdout: one row a run, the two programs one after the other.
softdrop=$1 fftbase=$2 pairs=${3:-3}
now() { date +%s.%N; }
printf 'S\tA\tN\tL\tpair\tsoftdrop_s\tfftbase_s\tratio\n'
# S A log2N L: the README's two scenes
for scene in "1e-3 1e-5 23 16" "1 1e-3 24 32"; do
  set -- $scene
  S=$1 A=$2 lg=$3 L=$4 n=$((1 << $3))
  p=1
  while [ $p -le "$pairs" ]; do
    t0=$(now)
    "$softdrop" solve --method fft --softness "$S" --width "$A" --grid $n --period "$L" \
      --tol 1e-8 >/dev/null 2>&1
    t1=$(now)
    "$fftbase" "$S" "$A" "$lg" "$L" 2 >/dev/null 2>&1
    t2=$(now)
    awk -v S="$S" -v A="$A" -v n=$n -v L="$L" -v p=$p -v a="$t0" -v b="$t1" -v c="$t2" \
      'BEGIN { printf "%s\t%s\t%d\t%s\t%d\t%.3f\t%.3f\t%.2f\n", S, A, n, L, p, b - a, c - b, (b - a) / (c - b) }'
    p=$((p + 1))
  done
done
