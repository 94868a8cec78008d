#!/bin/sh
# test_cli.sh: the command-line contract (doc/interface.md): exit codes, JSON
# keys, and bad input (exit 2, one line on stderr naming the option,
# nothing on stdout, no file created or overwritten).
SOFTDROP=${SOFTDROP:-./src/softdrop}
STRICT_READ=${STRICT_READ:-./tests/strict_read}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0 skip=0
ok() { pass=$((pass + 1)); echo "ok  : $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }
skipped() { skip=$((skip + 1)); echo "skip: $1"; }

# bad input: exit 2, one stderr line mentioning $2, empty stdout, no file
expect_bad() {
  want=$1; shift
  rm -f "$tmp/prof.txt"
  "$SOFTDROP" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  lines=$(wc -l <"$tmp/err")
  if [ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && [ "$lines" -eq 1 ] &&
     grep -q -- "$want" "$tmp/err" && [ ! -e "$tmp/prof.txt" ]; then
    ok "rejects $* ($(cat "$tmp/err"))"
  else
    bad "$* : rc=$rc stdout=$(wc -c <"$tmp/out")B stderr=$(cat "$tmp/err")"
  fi
}

P="--profile $tmp/prof.txt"
expect_bad --softness --softness -1 $P
expect_bad --softness --softness nan $P
expect_bad --softness --softness inf $P
expect_bad --softness --softness 1e9 $P
expect_bad --softness --softness 1x $P
expect_bad --softness --softness
expect_bad --gamma-ratio --gamma-ratio 0 $P
expect_bad --gamma-ratio --gamma-ratio 2 $P
expect_bad --width --width -1e-5 $P
expect_bad --width --width 0.5 $P
expect_bad --tol --tol 0 $P
expect_bad --tol --tol 1 $P
expect_bad --geometry --geometry 3d $P
expect_bad --method --method magic $P
expect_bad --format --format xml $P
expect_bad "unknown option" --frobnicate 1 $P
expect_bad "unknown command" frobnicate
expect_bad "unexpected argument" solve stray $P
expect_bad --scene --scene "$tmp/missing.scene" $P
printf 'softness = 1\nsoftness = 2\n' >"$tmp/dup.scene"
expect_bad "duplicate key" --scene "$tmp/dup.scene" $P
printf 'softness = 1\nwidth 1e-5\n' >"$tmp/noeq.scene"
expect_bad "noeq.scene:2" --scene "$tmp/noeq.scene" $P
printf 'colour = blue\n' >"$tmp/key.scene"
expect_bad "key.scene:1: unknown option --colour" --scene "$tmp/key.scene" $P

# --thickness: its range, and what this version refuses with it
expect_bad "--thickness must be in \[1e-4, 1e3\]" --thickness 1e-5 --method fft $P
expect_bad "--thickness must be in \[1e-4, 1e3\]" --thickness 2e3 --method fft $P
expect_bad "--thickness must be a finite number" --thickness nan --method fft $P
expect_bad "--thickness must be a finite number" --thickness inf --method fft $P
# the axisymmetric layer with Dirac line forces is solved (exit 0)
"$SOFTDROP" solve --thickness 10 --width 0 --geometry axi --tol 1e-4 >"$tmp/o" 2>"$tmp/oe" && grep -q "^theta_sl" "$tmp/o" &&
  ok "solve --thickness 10 --width 0 --geometry axi: solved" ||
  bad "solve --thickness 10 --width 0 --geometry axi: rc=$? $(cat "$tmp/oe")"
expect_bad "--thickness with --geometry axi" --thickness 0.1 --method fft --geometry axi $P
expect_bad "--thickness is not available with bench" bench --thickness 0.1 --method fft
# the layer from validate: the three methods agree (exit 0)
"$SOFTDROP" validate --softness 1e-2 --width 1e-2 --thickness 0.05 --tol 1e-8 >"$tmp/v" 2>"$tmp/ve" &&
  grep -q "^# layer of thickness" "$tmp/v" && grep -q "agree within" "$tmp/v" &&
  ok "validate --thickness: the real-space, Fourier and quadrature columns agree" ||
  bad "validate --thickness: rc=$? $(cat "$tmp/ve")"
expect_bad "sweep point 1 (--thickness 1.0000000000000001e-05): --thickness must be in" sweep --vary thickness --from 1e-5 --to 1e-3 --points 2 --geometry axi
printf 'method = fft\nthickness = 1e-6\n' >"$tmp/thick.scene"
expect_bad "thick.scene:2: --thickness" --scene "$tmp/thick.scene" $P

# an existing profile file is not clobbered by a rejected run
echo keep >"$tmp/keep.txt"
"$SOFTDROP" --softness -1 --profile "$tmp/keep.txt" >/dev/null 2>&1
[ "$(cat "$tmp/keep.txt")" = keep ] && ok "rejected run leaves an existing file alone" ||
  bad "rejected run clobbered an existing file"

# unwritable profile path: exit 2 naming the path, no stdout
"$SOFTDROP" --width 0 --profile /nonexistent-dir/p.txt >"$tmp/out" 2>"$tmp/err"
rc=$?
[ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q /nonexistent-dir "$tmp/err" &&
  ok "unwritable profile path: exit 2 naming it" || bad "unwritable profile: rc=$rc"

# the default scene runs; JSON carries every key of doc/interface.md
"$SOFTDROP" solve --format json --profile "$tmp/p.txt" >"$tmp/j" 2>"$tmp/err"
rc=$?
[ $rc -eq 0 ] && ok "default scene solves (exit 0)" || bad "default scene: rc=$rc $(cat "$tmp/err")"
for k in theta theta_sl theta_sv theta_s epsilon h0 h1 F_el F_S F_gamma area \
         unknowns seconds error_estimate rcond ferr nonzeros nodes geometry softness gamma_ratio width method assembly; do
  grep -q "\"$k\": " "$tmp/j" && ok "json key $k" || bad "json key $k missing"
done
grep -qi nan "$tmp/j" && bad "NaN in JSON output" || ok "no NaN in JSON output"
# --compression: the factored system is smaller than the mesh, or the mesh itself
num() { sed -n "s/.*\"$1\": \([0-9]*\).*/\1/p" "$2"; }
"$SOFTDROP" solve --format json --compression off >"$tmp/jo" 2>/dev/null
if [ "$(num unknowns "$tmp/j")" -lt "$(num nodes "$tmp/j")" ] &&
   [ "$(num unknowns "$tmp/jo")" -eq "$(num nodes "$tmp/jo")" ]; then
  ok "--compression auto factors $(num unknowns "$tmp/j") of $(num nodes "$tmp/j") nodes, off all $(num unknowns "$tmp/jo")"
else bad "--compression: unknowns/nodes $(num unknowns "$tmp/j")/$(num nodes "$tmp/j"), off $(num unknowns "$tmp/jo")/$(num nodes "$tmp/jo")"; fi
expect_bad "--compression must be auto or off" solve --compression sometimes
# profile: four columns, the scene in # lines, ridge resolved near x = 1
nrows=$(grep -vc '^#' "$tmp/p.txt")
[ "$nrows" -gt 200 ] && ok "profile has $nrows rows" || bad "profile rows: $nrows"
near=$(awk '!/^#/ { d = $1 - 1; if (d < 0) d = -d; if (d > 0 && d < 1e-4) n++ } END { print n + 0 }' "$tmp/p.txt")
[ "$near" -gt 20 ] && ok "profile: $near points within 1e-4 of the contact line" || bad "profile near x=1: $near"
grep -q '^# softdrop profile: geometry 2d, softness 1,' "$tmp/p.txt" && ok "profile header names the scene" ||
  bad "profile header"

# command line wins over the scene file
printf '# a scene\nsoftness = 1e-3   # stiff\nwidth = 0\n' >"$tmp/s.scene"
"$SOFTDROP" --scene "$tmp/s.scene" --softness 2e-3 --format json >"$tmp/j2" 2>/dev/null
grep -q '"softness": 0.002,' "$tmp/j2" && grep -q '"width": 0,' "$tmp/j2" &&
  ok "scene file read, command line wins" || bad "scene file precedence: $(cat "$tmp/j2")"

# an unreachable tolerance is reported, not hidden: exit 1 with numbers
"$SOFTDROP" --tol 1e-12 --width 1e-12 --softness 1e8 --gamma-ratio 1e-3 --format json >"$tmp/j3" 2>"$tmp/e3"
rc=$?
if [ $rc -eq 0 ]; then ok "hard scene met 1e-12 (exit 0)"; 
elif [ $rc -eq 1 ] && grep -q error_estimate "$tmp/j3" && grep -q warning "$tmp/e3"; then
  ok "hard scene: exit 1 with numbers and a warning"
else bad "hard scene: rc=$rc"; fi

# the bench command runs and prints both methods
"$SOFTDROP" bench --softness 1e-3 --width 1e-2 --gamma-ratio 0.3 >"$tmp/b" 2>&1
rc=$?
[ $rc -eq 0 ] && grep -q "^bie" "$tmp/b" && grep -q "^fft" "$tmp/b" && ok "bench: real-space and FFT rows" || bad "bench: rc=$rc"

# sweep: rows in order, shards that recombine, bad input refused
"$SOFTDROP" sweep --width 0 --from 1e-3 --to 1e1 --points 5 >"$tmp/sw" 2>"$tmp/swe"
rc=$?
rows=$(tail -n +2 "$tmp/sw" | wc -l)
sorted=$(tail -n +2 "$tmp/sw" | cut -f2 | sort -g | tr '\n' ' ')
inorder=$(tail -n +2 "$tmp/sw" | cut -f2 | tr '\n' ' ')
[ $rc -eq 0 ] && [ "$rows" -eq 5 ] && [ "$sorted" = "$inorder" ] && head -1 "$tmp/sw" | grep -q "^geometry.softness" &&
  ok "sweep: header and 5 rows in order ($inorder)" || bad "sweep: rc=$rc rows=$rows $(cat "$tmp/swe")"
for k in 1 2; do "$SOFTDROP" sweep --width 0 --from 1e-3 --to 1e1 --points 5 --shard $k/2 --output "$tmp/sh$k" 2>/dev/null; done
strip() { cut -f1-21,23-25,28-30 "$1"; }
if [ -e "$tmp/sh1" ] && [ ! -e "$tmp/sh1.partial" ] &&
   [ "$( { tail -n +2 "$tmp/sh1"; tail -n +2 "$tmp/sh2"; } | cut -f1-21,23-25,28-30 | sort -t"$(printf '\t')" -k2,2g)" = "$(tail -n +2 "$tmp/sw" | cut -f1-21,23-25,28-30)" ]; then
  ok "sweep shards 1/2 + 2/2 sorted give the one-run table"
else bad "sweep shards do not recombine"; fi
expect_bad "--vary must be one of" sweep --vary colour --from 1 --to 2 --points 3
expect_bad "--points" sweep --from 1e-3 --to 1 --points 0
expect_bad "sweep point 1" sweep --from 1e-13 --to 1 --points 3
expect_bad "--shard" sweep --from 1e-3 --to 1 --points 3 --shard 3/2
expect_bad "--output" sweep --from 1e-3 --to 1e-2 --points 2 --output /nonexistent-dir/t.tsv
"$SOFTDROP" sweep --width 0 --from 1e-3 --to 1e-2 --points 2 --table csv >"$tmp/c" 2>/dev/null
[ "$(head -1 "$tmp/c" | tr -cd , | wc -c)" -eq 29 ] && ok "sweep --table csv: 30 columns" || bad "csv columns"
"$SOFTDROP" sweep --width 0 --from 1e-3 --to 1e-2 --points 2 --table jsonl >"$tmp/j" 2>/dev/null
[ "$(grep -c '^{"geometry"' "$tmp/j")" -eq 2 ] && ok "sweep --table jsonl: one object a line" || bad "jsonl rows"

# faults: a full disk, and a sweep interrupted by SIGINT
if [ -c /dev/full ]; then
"$SOFTDROP" solve --width 0 >/dev/full 2>"$tmp/fe"
rc=$?
[ $rc -eq 2 ] && grep -q "standard output" "$tmp/fe" && ok "solve >/dev/full: exit 2 with a message" || bad "solve >/dev/full: rc=$rc"
"$SOFTDROP" sweep --width 0 --from 1e-3 --to 1 --points 3 >/dev/full 2>"$tmp/fe"
rc=$?
[ $rc -eq 2 ] && grep -q "cannot write" "$tmp/fe" && ok "sweep >/dev/full: exit 2 with a message" || bad "sweep >/dev/full: rc=$rc $(cat "$tmp/fe")"
else
  skipped "solve and sweep >/dev/full: /dev/full is not the full device (character device 1,7) here"
  skipped "sweep >/dev/full"
fi
"$SOFTDROP" sweep --width 1e-9 --tol 1e-10 --from 1e-3 --to 1e3 --points 400 --output "$tmp/int.tsv" 2>"$tmp/ie" &
pid=$!
for i in $(seq 1 300); do
  [ "$(wc -l <"$tmp/int.tsv.partial" 2>/dev/null || echo 0)" -ge 2 ] && break
  sleep 0.1
done
kill -INT $pid
wait $pid
rc=$?
rows=$(tail -n +2 "$tmp/int.tsv.partial" 2>/dev/null | wc -l)
whole=$(awk -F"\t" 'NF != 30 { bad++ } END { print bad + 0 }' "$tmp/int.tsv.partial" 2>/dev/null)
if [ $rc -eq 130 ] && [ "$rows" -ge 1 ] && [ "$whole" = 0 ] && [ ! -e "$tmp/int.tsv" ] && grep -q interrupted "$tmp/ie"; then
  ok "sweep interrupted by SIGINT: exit 130, $rows whole rows kept in FILE.partial"
else bad "sweep SIGINT: rc=$rc rows=$rows badlines=$whole $(cat "$tmp/ie")"; fi

# the rigid solid writes a flat profile
"$SOFTDROP" --softness 0 --profile "$tmp/flat.prof" >/dev/null 2>&1
rc=$?
[ $rc -eq 0 ] && [ "$(grep -vc '^#' "$tmp/flat.prof")" -gt 100 ] && ok "S = 0: flat profile written" || bad "S = 0 profile: rc=$rc"

# the Fourier method and validate
"$SOFTDROP" --method fft --softness 1e-3 --width 1e-2 --tol 1e-6 --format json >"$tmp/f" 2>"$tmp/fe"
rc=$?
{ [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && grep -q '"method": "fft"' "$tmp/f" &&
  ok "--method fft solves (exit $rc)" || bad "--method fft: rc=$rc $(cat "$tmp/fe")"
expect_bad "largest grid that fits" --method fft --width 1e-11 --tol 1e-10
expect_bad "whole number of points" --method fft --grid 1000 --period 3
expect_bad "--grid N" --method fft --grid 18 --period 1
expect_bad "--profile with --method fft needs --width > 0" --method fft --width 0 --softness 1e-6 --tol 1e-4 --profile "$tmp/prof.txt"
rm -f "$tmp/prof.txt"
"$SOFTDROP" --method fft --softness 1e-3 --width 1e-2 --tol 1e-6 --thickness 0.1 --profile "$tmp/prof.txt" >"$tmp/f" 2>"$tmp/fe"
rc=$?
{ [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && grep -q "^# layer of thickness 0.1" "$tmp/prof.txt" &&
  ok "--method fft --thickness writes the profile (exit $rc)" || bad "--method fft --profile: rc=$rc $(cat "$tmp/fe")"
"$SOFTDROP" validate --softness 1e-3 --width 1e-2 --tol 1e-6 >"$tmp/v" 2>"$tmp/ve"
rc=$?
[ $rc -eq 0 ] && grep -q "agree within" "$tmp/v" && ok "validate: bie, fft and quadrature agree" ||
  bad "validate: rc=$rc $(cat "$tmp/ve")"
printf '1 2\n1.5 oops\n' >"$tmp/bad.prof"
expect_bad "bad.prof:2: expected numbers" validate --against "$tmp/bad.prof"
printf '1 2 3\n1.5 2\n' >"$tmp/cols.prof"
expect_bad "cols.prof:2: expected 3 columns" validate --against "$tmp/cols.prof"
"$SOFTDROP" solve --width 1e-3 --softness 1e-2 --profile "$tmp/mine.prof" >/dev/null 2>&1
awk '!/^#/ { print $1, $2, $3 }' "$tmp/mine.prof" >"$tmp/mine3.prof"
"$SOFTDROP" validate --width 1e-3 --softness 1e-2 --against "$tmp/mine3.prof" >"$tmp/va" 2>&1
rc=$?
maxd=$(awk '/^max \|h - h_bie\|  / { print $5 }' "$tmp/va")
# an empty or non-numeric field is a failure, not a zero
[ $rc -eq 0 ] && awk -v d="$maxd" 'BEGIN { exit !(d ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/ && d + 0 < 1e-12) }' &&
  ok "validate --against its own profile: max difference $maxd" || bad "validate --against: rc=$rc $(cat "$tmp/va")"

# the axisymmetric drop reports volume, not area; validate compares with Hankel
"$SOFTDROP" solve --geometry axi --tol 1e-6 --format json >"$tmp/axi" 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] && grep -q '"volume"' "$tmp/axi" && ! grep -q '"area"' "$tmp/axi" &&
  ok "solve --geometry axi: exit 0, key volume and no area" || bad "solve --geometry axi: rc=$rc $(cat "$tmp/err")"
"$SOFTDROP" validate --geometry axi --width 1e-3 --softness 0.1 --tol 1e-8 >"$tmp/va" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q "Hankel" "$tmp/va" && ok "validate --geometry axi agrees with the Hankel transform" ||
  bad "validate --geometry axi: rc=$rc $(cat "$tmp/va")"
expect_bad "--geometry axi with --method fft" solve --geometry axi --method fft
# --fixed-volume with --profile: the profile of the drop found, R/R0 in its header
rm -f "$tmp/fv.txt"
"$SOFTDROP" solve --fixed-volume --width 0 --softness 0.1 --tol 1e-6 --profile "$tmp/fv.txt" >/dev/null 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q '^# fixed volume: R/R0 = ' "$tmp/fv.txt" && [ "$(grep -vc '^#' "$tmp/fv.txt")" -gt 100 ] &&
  ok "--fixed-volume --profile writes the profile of the drop found" || bad "--fixed-volume --profile: rc=$rc"
# ---- every output right, every file safe.  The file cases run in a
# scratch directory of their own.
scratch="$tmp/scratch"; mkdir -p "$scratch"
num1() { sed -n "s/.*\"$1\": \([-0-9.e+]*\).*/\1/p" "$2"; }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= t) }'; }

# the rigid solid takes --young: theta = theta_Y, area of the arc at 60 deg;
# --fixed-volume at S -> 0 tends to the rigid drop (R/R0 -> 1, dF -> 0)
"$SOFTDROP" solve --softness 0 --young 60 --format json >"$tmp/r" 2>/dev/null
near "$(num1 theta "$tmp/r")" 60 1e-9 && near "$(num1 area "$tmp/r")" 0.818913132405838 1e-12 &&
  ok "S = 0 --young 60: theta $(num1 theta "$tmp/r"), area $(num1 area "$tmp/r")" || bad "S = 0 --young 60: $(cat "$tmp/r")"
for g in 2d axi; do
  "$SOFTDROP" solve --geometry $g --softness 1e-10 --young 60 --fixed-volume --tol 1e-6 --format json >"$tmp/r" 2>/dev/null
  near "$(num1 R_over_R0 "$tmp/r")" 1 1e-6 && near "$(num1 dF_total "$tmp/r")" 0 1e-6 &&
    ok "$g --fixed-volume --young 60 at S = 1e-10: R/R0 $(num1 R_over_R0 "$tmp/r"), dF_total $(num1 dF_total "$tmp/r")" ||
    bad "$g --fixed-volume --young 60 at S = 1e-10: $(num1 R_over_R0 "$tmp/r") $(num1 dF_total "$tmp/r")"
  "$SOFTDROP" solve --geometry $g --softness 0 --young 60 --fixed-volume --format json >"$tmp/r" 2>/dev/null
  near "$(num1 R_over_R0 "$tmp/r")" 1 1e-12 && near "$(num1 dF_total "$tmp/r")" 0 1e-12 &&
    ok "$g --fixed-volume --young 60 at S = 0: the rigid reference itself" || bad "$g S = 0 --fixed-volume --young 60: $(cat "$tmp/r")"
done

# sweep points are checked as solve checks them
expect_bad "--young other than 90 with --method fft" sweep --method fft --vary young --from 60 --to 80 --points 3

# A = 0: h' at x = 1 is a number (the mean of the two sides), and validate
# takes softdrop's own four-column file
"$SOFTDROP" solve --width 0 --softness 0.1 --tol 1e-6 --profile "$tmp/a0.prof" >/dev/null 2>&1
if ! grep -qi nan "$tmp/a0.prof" && "$SOFTDROP" validate --width 0 --softness 0.1 --tol 1e-6 --against "$tmp/a0.prof" >"$tmp/va" 2>&1 &&
   dmax=$(awk '/^max \|h. - h._bie\|/ { print $5 }' "$tmp/va") && awk -v d="$dmax" 'BEGIN { exit !(d + 0 < 1e-9) }'; then
  ok "A = 0 profile: no NaN, validate --against reads it (max |h' - h'_bie| $dmax)"
else bad "A = 0 profile: $(grep -ci nan "$tmp/a0.prof") NaN lines; validate: $(grep "h' - h'" "$tmp/va")"; fi

# validate on a soft solid: the quadrature splits the lens off and compares
"$SOFTDROP" validate --softness 1e6 --width 0 >"$tmp/v" 2>"$tmp/ve"; rc=$?
dq=$(awk '$1 == "h1" { print $NF }' "$tmp/v")
[ $rc -eq 0 ] && [ ! -s "$tmp/ve" ] && awk -v d="$dq" 'BEGIN { exit !(d ~ /^[0-9.e+-]+$/ && d + 0 < 1e-9) }' &&
  ok "validate S = 1e6: the quadrature compares (h1 differs by $dq)" || bad "validate S = 1e6: rc=$rc h1 '$dq' $(cat "$tmp/ve")"
# and nothing compared is no agreement: exit 1 (the quadrature cannot
# resolve A = 1e-12 at S = 1e8, and the grid would not fit)
"$SOFTDROP" validate --softness 1e8 --gamma-ratio 1 --width 1e-12 >"$tmp/v" 2>"$tmp/ve"; rc=$?
[ $rc -eq 1 ] && grep -q "nothing was compared" "$tmp/ve" && ! grep -q agree "$tmp/v" &&
  ok "validate with no reference: exit 1, not 'agree'" || bad "validate with no reference: rc=$rc $(cat "$tmp/ve")"

# validate does not say 'agree' when a method missed --tol
# (a Fourier grid far too coarse for --tol: 2^12 points at 1e-10)
"$SOFTDROP" validate --grid 4096 --tol 1e-10 >"$tmp/v" 2>"$tmp/ve"; rc=$?
[ $rc -eq 1 ] && ! grep -q agree "$tmp/v" && grep -q "did not reach --tol" "$tmp/ve" &&
  ok "validate: a missed --tol is exit 1 with a warning, not 'agree'" || bad "validate missed tol: rc=$rc $(cat "$tmp/ve")"
# (a scene the real-space solve cannot bring to --tol: unequal tensions
# at --tol 1e-12, where the grading depth at the jump of the solid
# tension leaves 7e-12)
missed="--young 60 --softness 1e-2 --width 1e-3 --tol 1e-12"
"$SOFTDROP" validate $missed --against "$tmp/mine.prof" >/dev/null 2>"$tmp/ve"; rc=$?
[ $rc -eq 1 ] && grep -q "did not reach --tol" "$tmp/ve" && ok "validate --against: a missed --tol is exit 1 with a warning" ||
  bad "validate --against missed tol: rc=$rc $(cat "$tmp/ve")"
# the rigid solid against a file: compared with the flat profile
for extra in "" "--young 60" "--nonlinear"; do
  "$SOFTDROP" validate --softness 0 $extra --against "$tmp/mine.prof" >"$tmp/v" 2>"$tmp/ve"; rc=$?
  [ $rc -eq 0 ] && [ ! -s "$tmp/ve" ] && grep -q "^max |h - h_bie|" "$tmp/v" &&
    ok "validate --softness 0 $extra --against: flat reference, exit 0" || bad "validate --softness 0 $extra --against: rc=$rc $(cat "$tmp/ve")"
done
"$SOFTDROP" validate --young 60 --softness 100 --tol 1e-5 >/dev/null 2>"$tmp/ve"; rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/ve" ] && ok "validate --young: the limits beside a solve that meets --tol, exit 0" ||
  bad "validate --young: rc=$rc stderr '$(cat "$tmp/ve")'"
# (the path of --young and --nonlinear, beside their limits)
"$SOFTDROP" validate $missed >/dev/null 2>"$tmp/ve"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l <"$tmp/ve")" -eq 1 ] && ok "validate --young, missed --tol: exit 1 says why ($(cat "$tmp/ve"))" ||
  bad "validate --young missed tol: rc=$rc stderr '$(cat "$tmp/ve")'"

# a grid whose estimate grids miss the contact line is refused before the
# solve (it read past the grid, and GSL's minimizer aborted the process)
expect_bad "inside the estimate's grid" solve --method fft --grid 64 --period 1 --width 1e-2 --tol 1e-2
expect_bad "inside the estimate's grid" solve --method fft --grid 32 --period 2 --width 1e-2 --tol 1e-2
expect_bad "inside the estimate's grid" sweep --method fft --grid 64 --period 1 --width 1e-2 --tol 1e-2 --from 1e-3 --to 1 --points 2 --output "$scratch/f.tsv"
[ ! -e "$scratch/f.tsv.partial" ] && ok "refused fft sweep leaves no .partial" || bad "refused fft sweep left a .partial"
# coarse but legal grids: exit 0 or 1, never a signal
for g in "64 8" "128 4" "256 16"; do
  set -- $g
  "$SOFTDROP" solve --method fft --grid $1 --period $2 --width 1e-2 --tol 1e-2 --format json >"$tmp/f" 2>"$tmp/fe"; rc=$?
  [ $rc -le 1 ] && "$STRICT_READ" json "$tmp/f" theta >/dev/null && ok "fft --grid $1 --period $2: exit $rc, JSON whole" ||
    bad "fft --grid $1 --period $2: rc=$rc $(head -c 200 "$tmp/fe")"
done

# out of memory is a clean exit 1, never a spin or a crash (not under the
# sanitizers: their shadow memory does not fit under these limits)
if ( ulimit -v 300000 2>/dev/null && "$SOFTDROP" --help >/dev/null 2>&1 ) && command -v timeout >/dev/null; then
  for m in 100000 150000 300000; do
    ( ulimit -v $m; timeout 120 "$SOFTDROP" solve --tol 1e-6 >/dev/null 2>"$tmp/me" ); rc=$?
    { [ $rc -eq 0 ] || { [ $rc -eq 1 ] && grep -q "out of memory" "$tmp/me" && [ "$(wc -l <"$tmp/me")" -eq 1 ]; }; } &&
      ok "ulimit -v $m: exit $rc $(cat "$tmp/me")" || bad "ulimit -v $m: rc=$rc $(head -c 200 "$tmp/me")"
  done
  ( ulimit -v 600000; timeout 120 "$SOFTDROP" sweep --points 1000000 --shard 1/1000000 --from 1e-3 --to 1 --tol 1e-4 >"$tmp/mo" 2>"$tmp/me" ); rc=$?
  [ $rc -le 1 ] && [ "$(wc -l <"$tmp/mo")" -eq 2 ] && ok "sweep --points 1000000 --shard 1/1000000 under ulimit -v 600000: exit $rc, one row" ||
    bad "sweep --shard 1/1000000 under ulimit: rc=$rc $(head -c 200 "$tmp/me")"
else
  for k in 1 2 3 4; do skipped "memory-limit check $k (ulimit -v or timeout not usable here)"; done
fi

# files: only regular files are written; nothing is written through a link
ln -s "$scratch/target" "$scratch/link.prof"; echo keep >"$scratch/target"
"$SOFTDROP" solve --tol 1e-4 --profile "$scratch/link.prof" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && [ -L "$scratch/link.prof" ] && [ "$(cat "$scratch/target")" = keep ] && [ ! -s "$tmp/out" ] &&
  ok "--profile onto a symlink: refused, link and target kept" || bad "--profile symlink: rc=$rc"
# (a FIFO in the scratch directory stands for a device: a faulty binary
# must not be able to replace a real device node while it is tested)
if mkfifo "$scratch/fifo" 2>/dev/null; then
  "$SOFTDROP" solve --tol 1e-4 --profile "$scratch/fifo" >/dev/null 2>"$tmp/err"; rc=$?
  [ $rc -eq 2 ] && [ -p "$scratch/fifo" ] && grep -q "not a regular file" "$tmp/err" &&
    ok "--profile onto a FIFO: refused, still a FIFO" || bad "--profile FIFO: rc=$rc $(cat "$tmp/err")"
else skipped "--profile onto a FIFO (mkfifo failed)"; fi
mkdir "$scratch/dir"
expect_bad "is a directory" solve --profile "$scratch/dir"
expect_bad "is a directory" sweep --from 1e-3 --to 1 --points 2 --output "$scratch/dir"
[ ! -e "$scratch/dir.partial" ] && ok "--output DIR leaves no DIR.partial" || bad "--output DIR left DIR.partial"
(cd "$scratch" && "$SOFTDROP" sweep --from 1e-3 --to 1 --points 2 --output '' >/dev/null 2>"$tmp/err"); rc=$?
[ $rc -eq 2 ] && [ ! -e "$scratch/.partial" ] && ok "--output '': exit 2 before any work, no .partial" || bad "--output '': rc=$rc"
# a bad --profile path is found before the solve (this scene takes ~30 s)
t0=$(date +%s)
"$SOFTDROP" solve --geometry axi --young 60 --fixed-volume --nonlinear --profile /nonexistent-dir/p.txt >/dev/null 2>"$tmp/err"; rc=$?
t1=$(date +%s)
[ $rc -eq 2 ] && [ $((t1 - t0)) -le 2 ] && ok "--profile /nonexistent-dir/p.txt: exit 2 in $((t1 - t0)) s, before the solve" ||
  bad "--profile bad path: rc=$rc after $((t1 - t0)) s"
# what only solve writes is refused by the other commands, not ignored
expect_bad "--profile is for solve" validate --profile "$scratch/vp.txt"
expect_bad "--profile is for solve" bench --profile "$scratch/bp.txt"
expect_bad "--format json is for solve" bench --format json
expect_bad "--format json is for solve" sweep --format json --points 2
[ ! -e "$scratch/vp.txt" ] && [ ! -e "$scratch/bp.txt" ] && ok "validate/bench --profile: no file written" || bad "validate/bench --profile wrote a file"
# a FILE.partial already there (another sweep writing it, or an interrupted
# one) is refused before any work, and left as it is
echo "rows of another sweep" >"$scratch/st.tsv.partial"
expect_bad "exists" sweep --from 1 --to 2 --points 2 --tol 1e-4 --output "$scratch/st.tsv"
[ "$(cat "$scratch/st.tsv.partial")" = "rows of another sweep" ] && [ ! -e "$scratch/st.tsv" ] &&
  ok "sweep --output: an existing FILE.partial is kept, no FILE written" || bad "existing .partial was replaced"
# numbers that cannot be computed are a failed solve, never NaN on stdout
"$SOFTDROP" solve --young 1e-6 --tol 1e-3 --format json >"$tmp/yn" 2>"$tmp/yne"; rc=$?
[ $rc -eq 1 ] && ! grep -qi nan "$tmp/yn" && [ "$(wc -l <"$tmp/yne")" -eq 1 ] &&
  ok "--young 1e-6: exit 1, one line, no NaN on stdout" || bad "--young 1e-6: rc=$rc $(head -c 200 "$tmp/yn")"
# a planted symlink at FILE.partial is not followed
echo secret >"$scratch/victim"; ln -s "$scratch/victim" "$scratch/s.tsv.partial"
"$SOFTDROP" sweep --tol 1e-4 --from 1e-3 --to 1e-2 --points 2 --output "$scratch/s.tsv" >/dev/null 2>"$tmp/err"; rc=$?
[ "$(cat "$scratch/victim")" = secret ] && [ -L "$scratch/s.tsv.partial" ] && [ $rc -eq 2 ] &&
  ok "sweep --output: a planted FILE.partial symlink is refused, its target kept" || bad "planted .partial: rc=$rc, victim '$(cat "$scratch/victim")'"
# permissions follow the umask (0666 & ~umask) for profiles and tables
(cd "$scratch" && umask 022 && { "$SOFTDROP" solve --tol 1e-4 --profile m.prof >/dev/null 2>&1;
  "$SOFTDROP" sweep --tol 1e-4 --from 1e-3 --to 1e-2 --points 2 --output m.tsv >/dev/null 2>&1; })
pm=$(ls -l "$scratch/m.prof" | cut -c1-10); tm=$(ls -l "$scratch/m.tsv" | cut -c1-10)
[ "$pm" = "-rw-r--r--" ] && [ "$tm" = "-rw-r--r--" ] && ok "umask 022: profile $pm, table $tm" || bad "umask 022: profile $pm, table $tm"
(cd "$scratch" && umask 077 && "$SOFTDROP" sweep --tol 1e-4 --from 1e-3 --to 1e-2 --points 2 --output p.tsv >/dev/null 2>&1)
tm=$(ls -l "$scratch/p.tsv" | cut -c1-10)
[ "$tm" = "-rw-------" ] && ok "umask 077: table $tm" || bad "umask 077: table $tm"
# a legal 250-character name
long=$(printf '%0250d' 0)
"$SOFTDROP" solve --tol 1e-4 --profile "$scratch/$long" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -le 1 ] && [ -s "$scratch/$long" ] && ok "--profile with a 250-character name" || bad "--profile long name: rc=$rc $(cat "$tmp/err")"
rm -f "$scratch/$long"
"$SOFTDROP" sweep --tol 1e-4 --from 1e-3 --to 1e-2 --points 2 --output "$scratch/$long" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -le 1 ] && [ "$(wc -l <"$scratch/$long")" -eq 3 ] && ok "--output with a 250-character name" || bad "--output long name: rc=$rc $(cat "$tmp/err")"
[ -z "$(ls -A "$scratch" | grep softdrop-)" ] && ok "no temporary file left behind" || bad "temporary files left: $(ls -A "$scratch" | grep softdrop-)"

# SIGINT while a finished row waits for a slower one before it: both rows
# are written (the second scene is fast, the first slow)
OMP_NUM_THREADS=2 "$SOFTDROP" sweep --geometry axi --young 60 --vary tol --from 1e-11 --to 1e-3 --points 2 --output "$scratch/o.tsv" 2>"$tmp/ie" &
pid=$!
sleep 2
kill -INT $pid
wait $pid; rc=$?
rows=$(tail -n +2 "$scratch/o.tsv.partial" 2>/dev/null | wc -l)
said=$(sed -n 's/.*: \([0-9]*\) of 2 rows written.*/\1/p' "$tmp/ie")
if [ $rc -eq 0 ]; then skipped "ordered SIGINT (the sweep finished before the signal)"
elif [ $rc -eq 130 ] && [ "$rows" -ge 1 ] && [ "$said" = "$rows" ]; then
  ok "SIGINT during an ordered sweep: $rows of 2 rows kept, as said ($(cat "$tmp/ie"))"
else bad "ordered SIGINT: rc=$rc rows=$rows said '$said' $(cat "$tmp/ie")"; fi
"$SOFTDROP" sweep --tol 1e-4 --from 1e-3 --to 1 --points 3 >/dev/full 2>"$tmp/fe"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$tmp/fe")" -eq 1 ] && ok "sweep >/dev/full: one line ($(cat "$tmp/fe"))" || bad "sweep >/dev/full: rc=$rc $(cat "$tmp/fe")"
# a write error on the table (a file-size limit, SIGXFSZ ignored): one line
# saying how many rows the file really holds, and only whole rows in it
rm -f "$scratch/x.tsv.partial"
( trap '' XFSZ; ulimit -f 2 2>/dev/null && "$SOFTDROP" sweep --tol 1e-4 --width 0 --from 1e-3 --to 1 --points 12 --output "$scratch/x.tsv" 2>"$tmp/xe" ); rc=$?
if [ -s "$tmp/xe" ] || [ $rc -ne 0 ]; then
  held=$(sed -n 's/.*holds \([0-9]*\) of 12 rows.*/\1/p' "$tmp/xe")
  lines=$(wc -l <"$scratch/x.tsv.partial" 2>/dev/null)
  lastnl=$(tail -c 1 "$scratch/x.tsv.partial" | od -An -c | tr -d ' ')
  [ $rc -eq 2 ] && [ "$(wc -l <"$tmp/xe")" -eq 1 ] && [ -n "$held" ] && [ "$lines" -eq $((held + 1)) ] && [ "$lastnl" = '\n' ] &&
    ok "write error: one line, the file holds what it says ($(cat "$tmp/xe"))" ||
    bad "write error: rc=$rc lines=$lines held='$held' last='$lastnl' $(cat "$tmp/xe")"
else skipped "write error (ulimit -f not usable here)"; fi

# messages and exit codes
expect_bad "is a directory" --scene "$scratch/dir"
printf 'width = 1e-5\nsoftness = -1\n' >"$tmp/range.scene"
expect_bad "range.scene:2: --softness must be" --scene "$tmp/range.scene"
expect_bad "--period must be > 0" --method fft --period -4
expect_bad "--period must be > 0" --method fft --period 0
expect_bad "--grid applies to --method fft only" --grid 64
expect_bad "--period applies to --method fft only" --period 2
expect_bad "--fft-far-field applies to --method fft only" --fft-far-field none
expect_bad "got 100000010" --softness 1.0000001e8
expect_bad "unknown option --bogus" validate --bogus
expect_bad "--from needs a finite number" sweep --from '' --to 1 --points 2
expect_bad "sweep needs --from (the first value of --softness)" sweep --to 1 --points 2
expect_bad "sweep needs --to (the last value of --softness)" sweep --from 1 --points 2
expect_bad "--shard" sweep --from 1 --to 2 --points 2 --shard 1/2x
expect_bad "is a directory" validate --against "$scratch/dir"
printf '0 1e-310 0\n0.5 0 0\n2 0 0\n' >"$tmp/sub.prof"
"$SOFTDROP" validate --tol 1e-4 --against "$tmp/sub.prof" >/dev/null 2>&1; rc=$?
[ $rc -ne 2 ] && ok "validate --against reads subnormal numbers (exit $rc)" || bad "validate --against subnormal: exit 2"

# ---- red-team findings (each check failed on the binary before its fix)
# 1. a file-size limit (ulimit -f) is a write error: SIGXFSZ no longer kills
#    softdrop with its temporary file left behind; one line, no file
xd="$scratch/xfsz"; mkdir -p "$xd"
( ulimit -f 4 2>/dev/null && "$SOFTDROP" solve --tol 1e-4 --profile "$xd/p.txt" >"$tmp/out" 2>"$tmp/err" ); rc=$?
if ( ulimit -f 4 ) 2>/dev/null; then
  [ $rc -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "--profile: cannot write" "$tmp/err" &&
    [ ! -e "$xd/p.txt" ] && [ -z "$(ls -A "$xd")" ] && [ ! -s "$tmp/out" ] &&
    ok "--profile under ulimit -f 4: exit 2, one line, no file and no temporary ($(cat "$tmp/err"))" ||
    bad "--profile under ulimit -f 4: rc=$rc, left '$(ls -A "$xd")', $(cat "$tmp/err")"
else skipped "--profile under ulimit -f (ulimit -f not usable here)"; fi
#    the signals that end a solve remove its temporary profile first
#    (SIGHUP too, not only SIGINT and SIGTERM); the slow scene takes ~30 s
for sig in HUP TERM; do
  sd="$scratch/sig$sig"; mkdir -p "$sd"
  "$SOFTDROP" solve --geometry axi --young 60 --fixed-volume --nonlinear --profile "$sd/p.txt" >/dev/null 2>&1 &
  pid=$!
  for i in $(seq 1 50); do [ -n "$(ls -A "$sd")" ] && break; sleep 0.1; done
  made=$(ls -A "$sd")
  kill -$sig $pid; wait $pid; rc=$?
  if [ $rc -eq 0 ]; then skipped "solve SIG$sig (the solve finished first)"
  elif [ -n "$made" ] && [ $rc -gt 128 ] && [ -z "$(ls -A "$sd")" ]; then
    ok "solve killed by SIG$sig (exit $rc): its temporary $made removed, no profile"
  else bad "solve SIG$sig: rc=$rc, made '$made', left '$(ls -A "$sd")'"; fi
done
#    a sweep whose --output is too long for FILE.partial writes to a
#    temporary file: SIGINT removes it (and says so)
sd="$scratch/sigsweep"; mkdir -p "$sd"; long=$(printf '%0250d' 0)
"$SOFTDROP" sweep --width 1e-9 --tol 1e-10 --from 1e-3 --to 1e3 --points 400 --output "$sd/$long" 2>"$tmp/ie" &
pid=$!
for i in $(seq 1 300); do
  t=$(ls -A "$sd" | grep softdrop- | head -n 1)
  [ -n "$t" ] && [ "$(wc -l <"$sd/$t" 2>/dev/null || echo 0)" -ge 2 ] && break
  sleep 0.1
done
kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] && [ -z "$(ls -A "$sd")" ] && [ "$(wc -l <"$tmp/ie")" -eq 1 ] && grep -q "removed" "$tmp/ie" &&
  ok "sweep SIGINT with a temporary for FILE.partial: exit 130, nothing left ($(cat "$tmp/ie"))" ||
  bad "sweep SIGINT with a long --output: rc=$rc, left '$(ls -A "$sd" | cut -c1-40)', $(cat "$tmp/ie")"

# 2. a FIFO (or any file but a regular one) as an input is refused at once,
#    never waited on (the old binary blocked for ever: timeout 20)
if mkfifo "$scratch/in.fifo" 2>/dev/null && command -v timeout >/dev/null; then
  for c in "--scene $scratch/in.fifo" "validate --against $scratch/in.fifo" "sweep --scene $scratch/in.fifo --from 1 --to 2 --points 2"; do
    set -- $c
    opt=--scene; [ "$1" = validate ] && opt=--against
    timeout 20 "$SOFTDROP" "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
    [ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$opt .*must be a regular file" "$tmp/err" &&
      ok "$c: refused at once ($(cat "$tmp/err"))" || bad "$c: rc=$rc $(cat "$tmp/err")"
  done
else for k in 1 2 3; do skipped "FIFO inputs (mkfifo or timeout not usable here)"; done; fi

# 3. an empty value in a scene file is an error for every key (nonlinear =
#    once turned the option on)
for k in nonlinear fixed-volume softness gamma-ratio width tol young period grid geometry method assembly compression fft-far-field format; do
  printf '# an empty value\n%s =   # nothing\n' "$k" >"$tmp/empty.scene"
  expect_bad "empty.scene:2: key $k has an empty value (it takes " --scene "$tmp/empty.scene" $P
done
expect_bad "--softness has an empty value" --softness= $P

# 4. a NUL byte is reported as such, with its line
printf 'tol = 1e-4\nsoftness = 1\000\n' >"$tmp/nul.scene"
expect_bad "nul.scene:2: NUL byte" --scene "$tmp/nul.scene" $P
printf '0 1e-3\n1 1\000e-3\n' >"$tmp/nul.prof"
expect_bad "nul.prof:2: NUL byte" validate --against "$tmp/nul.prof"

# 5. (the assembly echo: test_output.sh, every value from doc/interface.md's set)

# 6. numbers are plain decimal: no hexadecimal, no padding
for v in 0x1p-3 0x10 " 1" "1 " "	1" "+ 1" 1e 0x "1,5"; do
  expect_bad "--softness must be a finite number" --softness "$v" $P
done
printf 'softness = 0x1p-3\n' >"$tmp/hex.scene"
expect_bad "hex.scene:1: --softness must be a finite number" --scene "$tmp/hex.scene" $P
printf 'softness = \0141\n' | tr '\141' '\f' >"$tmp/ff.scene"
expect_bad "ff.scene:1: --softness must be a finite number" --scene "$tmp/ff.scene" $P
expect_bad "--grid must be a whole number" --method fft --grid 0x100
expect_bad "--from needs a finite number" sweep --from 0x1p-3 --to 1 --points 2
expect_bad "--to needs a finite number" sweep --from 1e-3 --to " 1" --points 2
expect_bad "--points must be a whole number" sweep --from 1e-3 --to 1 --points " 2"
expect_bad "--points must be a whole number" sweep --from 1e-3 --to 1 --points 0x2
expect_bad "--shard must be K/N" sweep --from 1e-3 --to 1 --points 2 --shard " 1/2"
printf '0 0x1p-3\n1 0\n' >"$tmp/hex.prof"
expect_bad "hex.prof:1: expected numbers" validate --against "$tmp/hex.prof"
# doc/interface.md's own forms still read
"$SOFTDROP" solve --softness 1e-3 --gamma-ratio 0.5 --young 120 --width 1e-5 --tol 1e-4 --format json >"$tmp/j" 2>"$tmp/err"; rc=$?
[ $rc -le 1 ] && "$STRICT_READ" json "$tmp/j" >/dev/null && ok "1e-3, 0.5, 120 still read (exit $rc)" || bad "plain numbers: rc=$rc $(cat "$tmp/err")"

# 7. softdrop --help COMMAND is the command's own help
for c in solve sweep validate bench; do
  "$SOFTDROP" --help $c >"$tmp/h1" 2>"$tmp/err"; rc=$?
  "$SOFTDROP" $c --help >"$tmp/h2" 2>/dev/null
  [ $rc -eq 0 ] && [ -s "$tmp/h1" ] && cmp -s "$tmp/h1" "$tmp/h2" && head -n 1 "$tmp/h1" | grep -q "^usage: softdrop $c " &&
    ok "softdrop --help $c = softdrop $c --help" || bad "softdrop --help $c: rc=$rc, $(head -n 1 "$tmp/h1")"
done
"$SOFTDROP" help sweep | cmp -s - "$tmp/h2" 2>/dev/null; "$SOFTDROP" help sweep >"$tmp/h1"; "$SOFTDROP" sweep --help >"$tmp/h2"
cmp -s "$tmp/h1" "$tmp/h2" && ok "softdrop help sweep = softdrop sweep --help" || bad "softdrop help sweep"
expect_bad "unknown command 'frobnicate'" --help frobnicate
expect_bad "at most one command" --help solve sweep

# 8. a sweep refuses what it would ignore: the varied option given too, and
#    --to other than --from with --points 1 (then --to may be left out)
for k in softness gamma-ratio width tol young; do
  expect_bad "--$k conflicts with --vary $k" sweep --vary $k --$k 1e-3 --from 1e-3 --to 1e-2 --points 2
  expect_bad "--$k conflicts with --vary $k" sweep --vary $k --$k=1e-3 --from 1e-3 --to 1e-2 --points 2
done
expect_bad "--to 2 conflicts with --points 1" sweep --from 1e-3 --to 2 --points 1
"$SOFTDROP" sweep --tol 1e-4 --width 0 --from 1e-3 --points 1 >"$tmp/s1" 2>"$tmp/err"; rc=$?
"$SOFTDROP" sweep --tol 1e-4 --width 0 --from 1e-3 --to 1e-3 --points 1 >"$tmp/s2" 2>/dev/null; rc2=$?
[ $rc -eq 0 ] && [ $rc2 -eq 0 ] && [ "$(wc -l <"$tmp/s1")" -eq 2 ] && [ "$(cut -f2 "$tmp/s1" | tail -n 1)" = 0.001 ] &&
  [ "$(cut -f1-21 "$tmp/s1")" = "$(cut -f1-21 "$tmp/s2")" ] &&
  ok "sweep --points 1: --to left out, or equal to --from, one row at --from" || bad "sweep --points 1: rc=$rc/$rc2 $(cat "$tmp/err")"
# a scene file's value is a default the sweep overrides, as the command line does
printf 'softness = 5\n' >"$tmp/sv.scene"
"$SOFTDROP" sweep --scene "$tmp/sv.scene" --tol 1e-4 --width 0 --from 1e-3 --points 1 >"$tmp/s1" 2>/dev/null; rc=$?
[ $rc -eq 0 ] && [ "$(cut -f2 "$tmp/s1" | tail -n 1)" = 0.001 ] && ok "sweep --vary softness over a scene file's softness" ||
  bad "sweep over a scene file's softness: rc=$rc"
# --threads: the numbers do not depend on it (a 2100-row system, whose
# rows run in parallel, and a compressed one), JSON apart from seconds*
nosec() { tr ',' '\n' <"$1" | grep -v '"seconds'; }
for sc in "--softness 1 --width 1e-12 --tol 1e-10 --compression off" "--softness 1e-3 --width 1e-5"; do
  "$SOFTDROP" solve $sc --format json --threads 1 >"$tmp/t1" 2>/dev/null; rc=$?
  "$SOFTDROP" solve $sc --format json --threads 2 >"$tmp/t2" 2>/dev/null; rc2=$?
  [ $rc -eq 0 ] && [ $rc2 -eq 0 ] && [ -s "$tmp/t1" ] && [ "$(nosec "$tmp/t1")" = "$(nosec "$tmp/t2")" ] &&
    ok "--threads 1 and 2 give the same JSON apart from seconds ($sc)" ||
    bad "--threads 1 and 2 differ ($sc): rc=$rc/$rc2"
done
for v in 0 -1 1.5 1025 two; do
  expect_bad "--threads must be a whole number in \[1, 1024\]" solve --threads "$v" $P
done
expect_bad "--threads needs a value" solve --threads
expect_bad "--threads has an empty value" solve --threads=
expect_bad "--threads must be a whole number" sweep --threads 0 --from 1e-3 --points 1
printf 'threads = 2\n' >"$tmp/th.scene"
expect_bad "threads is not a scene key" solve --scene "$tmp/th.scene"
# FFTW and UMFPACK are loaded on first use (dynload.c): a dense real-space
# solve maps neither, a Fourier solve FFTW and a sparse one UMFPACK
# (glibc's loader names each object it opens under LD_DEBUG=files)
loads() { want=$1; shift
          LD_DEBUG=files "$SOFTDROP" solve --softness 1e-3 --tol 1e-6 "$@" 2>&1 >/dev/null |
            grep -c "file=$want"; }
if [ "$(LD_DEBUG=files "$SOFTDROP" --help 2>&1 >/dev/null | grep -c 'file=libc\.so')" -eq 0 ]; then
  skipped "the loader does not report what it opens (LD_DEBUG=files): first-use loading not checked"
else
  for lib in libfftw3 libumfpack; do
    n=$(loads $lib)
    [ "$n" -eq 0 ] && ok "a dense solve does not load $lib" || bad "a dense solve loads $lib ($n)"
  done
  n=$(loads libfftw3 --method fft)
  [ "$n" -gt 0 ] && ok "--method fft loads libfftw3 on first use" || bad "--method fft does not load libfftw3"
  n=$(loads libumfpack --assembly sparse)
  [ "$n" -gt 0 ] && ok "--assembly sparse loads libumfpack on first use" || bad "--assembly sparse does not load libumfpack"
  # LAPACK and BLAS too: --help maps no BLAS at all, a dense solve does
  # (the command starts that load on a thread of its own)
  blas='lib\(openblas\|lapack\|blas\)\.so'
  n=$(LD_DEBUG=files "$SOFTDROP" --help 2>&1 >/dev/null | grep -c "file=$blas")
  [ "$n" -eq 0 ] && ok "--help loads no LAPACK or BLAS" || bad "--help loads LAPACK or BLAS ($n)"
  n=$(loads "$blas")
  [ "$n" -gt 0 ] && ok "a dense solve loads LAPACK and BLAS on first use" || bad "a dense solve does not load LAPACK or BLAS"
fi
echo "$pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
