#!/bin/sh
# sweep.sh: the sweep of the paper's Fig. 3 (softdrop sweep --vary softness
# --from 1e-8 --to 1e4 --points 200 --width 1e-5, c = 0.1), whole process,
# timed as a user sees it (make bench; README "Speed of one scene").
# usage: sweep.sh SOFTDROP [RUNS] [softdrop options...]; writes one row a
# run: wall seconds, rows, rows within tolerance ("ok"), scenes per second,
# and the summed per-scene seconds of the library.
softdrop=$1 runs=${2:-1}
shift; [ $# -gt 0 ] && shift
now() { date +%s.%N; }
out=$(mktemp) || exit 1
trap 'rm -f "$out"' EXIT
printf 'run\twall_s\trows\trows_ok\tscenes_per_s\tsum_scene_seconds\n'
r=1
while [ $r -le "$runs" ]; do
  t0=$(now)
  "$softdrop" sweep --vary softness --from 1e-8 --to 1e4 --points 200 --width 1e-5 "$@" >"$out" 2>/dev/null
  t1=$(now)
  awk -F'\t' -v r=$r -v a="$t0" -v b="$t1" '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "status") st = i; if ($i == "seconds") sc = i } next }
    { n++; if ($st == "ok") ok++; s += $sc }
    END { w = b - a; printf "%d\t%.3f\t%d\t%d\t%.1f\t%.3f\n", r, w, n, ok, n / w, s }' "$out"
  r=$((r + 1))
done
