#!/bin/sh
# test_output.sh: every JSON object and table softdrop writes parses with a
# strict reader (tests/strict_read: numbers as numbers, strings from their
# sets, one column count), for every combination of --geometry, --young,
# --nonlinear, --fixed-volume, --assembly, --compression and --method, and
# the sweep tables (tsv, csv, jsonl; failed rows included).  Loose --tol and
# a small scene keep it short.
SOFTDROP=${SOFTDROP:-./src/softdrop}
READ=${STRICT_READ:-./tests/strict_read}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0 skip=0
ok() { pass=$((pass + 1)); echo "ok  : $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }
skipped() { skip=$((skip + 1)); echo "skip: $1"; }

base="--softness 0.1 --width 1e-3 --tol 1e-4"
sbase="--width 1e-3 --tol 1e-4" # a sweep varies the softness: not given too
common="geometry softness gamma_ratio width tol method assembly young nonlinear theta theta_sl theta_sv theta_s epsilon h0 h1 F_el F_S F_gamma unknowns seconds error_estimate rcond ferr nonzeros nodes"
for g in 2d axi; do
 for y in 90 60; do
  for nl in "" --nonlinear; do
   for fv in "" --fixed-volume; do
    for m in bie fft; do
     for a in dense sparse auto; do
      for c in auto off; do
       b=$base
       # the costly scenes (a Brent iteration of Newton solves, or the
       # axisymmetric unequal tensions with their shallow second mesh) once,
       # at the loosest tolerance: --assembly and --compression do not
       # change the Newton solve, whose echo the cheap scenes check
       if { [ -n "$nl" ] && [ -n "$fv" ]; } || { [ $g = axi ] && [ $y != 90 ] && [ -n "$nl$fv" ]; }; then
         [ $a$c = autoauto ] || continue
         b="--softness 0.1 --width 1e-2 --tol 1e-2"
       fi
       args="$b --geometry $g --young $y $nl $fv --method $m --assembly $a --compression $c"
       "$SOFTDROP" solve $args --format json >"$tmp/j" 2>"$tmp/e"
       rc=$?
       if [ $m = fft ] && { [ $g = axi ] || [ $y != 90 ] || [ -n "$nl" ] || [ -n "$fv" ]; }; then
         # refused as solve refuses it: exit 2, one line, nothing on stdout
         [ $rc -eq 2 ] && [ ! -s "$tmp/j" ] && [ "$(wc -l <"$tmp/e")" -eq 1 ] &&
           ok "refused: $args" || bad "$args: rc=$rc, expected 2 with one line"
         continue
       fi
       want="$common"
       [ $g = axi ] && want="$want volume" || want="$want area"
       [ -n "$nl" ] && want="$want newton_iterations newton_total"
       [ -n "$fv" ] && want="$want R_over_R0 dF_el dF_S dF_gamma dF_total"
       if { [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && r=$("$READ" json "$tmp/j" $want); then
         # the echo names what was used, as the factored matrix shows it
         # (dense: nonzeros = unknowns^2; the Newton Jacobian and the
         # bordered systems are dense whatever --assembly says); the
         # Fourier method assembles none and echoes --assembly as given
         # (doc/interface.md's set)
         nz=$(sed -n 's/.*"nonzeros": \([0-9]*\).*/\1/p' "$tmp/j")
         nu=$(sed -n 's/.*"unknowns": \([0-9]*\).*/\1/p' "$tmp/j")
         used=dense
         if [ $m = fft ]; then used=$a
         elif [ -n "$nz" ] && [ -n "$nu" ] && [ "$nz" -lt $((nu * nu)) ]; then used=sparse; fi
         if grep -q "\"assembly\": \"$used\"" "$tmp/j"; then ok "$args: $r"
         else bad "$args: assembly echo $(grep -o '"assembly": "[a-z]*"' "$tmp/j"), used $used"; fi
       else
         bad "$args: rc=$rc $r $(head -c 300 "$tmp/e")"
       fi
      done
     done
    done
   done
  done
 done
done

# the rigid solid, and the text never written as JSON garbage
for g in 2d axi; do
  for fv in "" --fixed-volume; do
    "$SOFTDROP" solve --softness 0 --young 60 --geometry $g $fv --format json >"$tmp/j" 2>"$tmp/e"
    rc=$?
    [ $rc -eq 0 ] && r=$("$READ" json "$tmp/j") && grep -q '"assembly": "auto"' "$tmp/j" &&
      ok "rigid $g $fv: $r" || bad "rigid $g $fv: rc=$rc $r"
  done
done
# the rigid solid assembles nothing and echoes --assembly as given, in
# every table a sweep writes (S = 0 is the first row)
for a in dense sparse auto; do
  "$SOFTDROP" solve --softness 0 --assembly $a --format json >"$tmp/j" 2>/dev/null
  grep -q "\"assembly\": \"$a\"" "$tmp/j" && r=$("$READ" json "$tmp/j") && ok "rigid --assembly $a: echoed ($r)" ||
    bad "rigid --assembly $a: $(grep -o '"assembly": "[a-z]*"' "$tmp/j")"
done
for t in tsv csv jsonl; do
  "$SOFTDROP" sweep $sbase --linear --from 0 --to 1e-2 --points 2 --table $t >"$tmp/s" 2>"$tmp/e"; rc=$?
  [ $rc -le 1 ] && r=$("$READ" $t "$tmp/s" assembly) && ok "sweep from S = 0 --table $t: $r" ||
    bad "sweep from S = 0 --table $t: rc=$rc $r $(head -c 200 "$tmp/e")"
done

# sweep tables: every format, the longest rows (--fixed-volume --nonlinear)
# and failed rows (the rigid solid cannot hold a volume that needs R <
# R0/2: softness 0 to a value is fine; here the Brent bracket fails)
for t in tsv csv jsonl; do
  for extra in "" "--fixed-volume --nonlinear" "--geometry axi --young 60" "--method fft"; do
    "$SOFTDROP" sweep $sbase $extra --from 1e-2 --to 1 --points 2 --table $t >"$tmp/s" 2>"$tmp/e"
    rc=$?
    if { [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && r=$("$READ" $t "$tmp/s" geometry status); then
      n=$(grep -c . "$tmp/s")
      [ $t = jsonl ] && want=2 || want=3
      [ "$n" -eq $want ] && ok "sweep --table $t $extra: $r" || bad "sweep --table $t $extra: $n lines"
    else bad "sweep --table $t $extra: rc=$rc $r $(head -c 200 "$tmp/e")"; fi
  done
  # --vary young keeps the varied value in every row, failed or not
  "$SOFTDROP" sweep $base --vary young --from 60 --to 120 --points 3 --linear --table $t >"$tmp/s" 2>"$tmp/e"
  rc=$?
  if r=$("$READ" $t "$tmp/s" young); then
    if [ $t = jsonl ]; then ys=$(grep -o '"young": [0-9.]*' "$tmp/s" | cut -d' ' -f2 | tr '\n' ' ')
    else ys=$(awk -F'[\t,]' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "young") c = i; next } { printf "%s ", $c }' "$tmp/s"); fi
    [ "$ys" = "60 90 120 " ] && ok "sweep --vary young --table $t: young column $ys" ||
      bad "sweep --vary young --table $t: young column '$ys'"
  else bad "sweep --vary young --table $t: $r"; fi
done

# --thickness: the key thickness, an input, only when given (the half-space
# has none), in solve's JSON and in every sweep table; --vary thickness
# puts it in the header of a half-space base
"$SOFTDROP" solve --method fft --thickness 0.1 --softness 1 --width 1e-2 --tol 1e-4 --format json >"$tmp/j" 2>"$tmp/e"
rc=$?
if [ $rc -eq 0 ] && r=$("$READ" json "$tmp/j" thickness theta h0 h1) && grep -q '"thickness": 0.10000000000000001' "$tmp/j"; then
  ok "solve --thickness 0.1: $r"
else bad "solve --thickness 0.1: rc=$rc $r $(head -c 200 "$tmp/e")"; fi
"$SOFTDROP" solve --method fft --softness 1 --width 1e-2 --tol 1e-4 --format json >"$tmp/j" 2>"$tmp/e"
grep -q thickness "$tmp/j" && bad "solve without --thickness writes the key" || ok "solve without --thickness: no thickness key"
# the real-space method on a layer, with the options it takes there
for extra in "" "--young 60" "--nonlinear" "--fixed-volume" "--assembly sparse" "--width 0" "--width 0 --young 60" \
             "--softness 10 --young 60" "--geometry axi" "--geometry axi --fixed-volume"; do
  "$SOFTDROP" solve --thickness 0.1 --softness 1e-2 --width 1e-2 --tol 1e-6 $extra --format json >"$tmp/j" 2>"$tmp/e"
  rc=$?
  if { [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && r=$("$READ" json "$tmp/j" thickness theta h0 h1 error_estimate) &&
     grep -q '"method": "bie"' "$tmp/j"; then
    ok "solve --method bie --thickness 0.1 $extra: $r"
  else bad "solve --method bie --thickness 0.1 $extra: rc=$rc $r $(head -c 200 "$tmp/e")"; fi
done
for m in fft bie; do for t in tsv csv jsonl; do
  "$SOFTDROP" sweep --method $m --softness 1 --width 1e-2 --tol 1e-4 --vary thickness --from 0.01 --to 10 --points 4 --table $t >"$tmp/s" 2>"$tmp/e"
  rc=$?
  if [ $rc -eq 0 ] && r=$("$READ" $t "$tmp/s" thickness theta status); then
    if [ $t = jsonl ]; then ts=$(grep -o '"thickness": [0-9.e-]*' "$tmp/s" | cut -d' ' -f2 | tr '\n' ' ')
    else ts=$(awk -F'[\t,]' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "thickness") c = i; next } { printf "%s ", $c }' "$tmp/s"); fi
    [ "$ts" = "0.01 0.10000000000000001 1 10 " ] && ok "sweep --method $m --vary thickness --table $t: thickness column $ts" ||
      bad "sweep --method $m --vary thickness --table $t: thickness column '$ts'"
  else bad "sweep --method $m --vary thickness --table $t: rc=$rc $r $(head -c 200 "$tmp/e")"; fi
done; done

# failed rows (inputs and status only) still read strictly and keep every
# input: a sweep under an address-space limit its solves do not fit in
# (not under the sanitizers, whose shadow memory needs more)
( ulimit -v 150000 2>/dev/null && "$SOFTDROP" sweep $base --vary young --from 60 --to 80 --points 2 --linear >"$tmp/s" 2>"$tmp/e" )
if grep -q 'failed$' "$tmp/s" 2>/dev/null; then
  r=$("$READ" tsv "$tmp/s" young nonlinear status) && ok "failed sweep rows: $r" || bad "failed rows: $r"
  cols=$(awk -F'\t' '/failed$/ { printf "%s,%s ", $8, $9 }' "$tmp/s")
  [ "$cols" = "60,0 80,0 " ] && ok "failed rows keep young and nonlinear ($cols)" || bad "failed rows young,nonlinear: '$cols'"
else
  for k in 1 2; do skipped "failed sweep rows (no failed row under ulimit -v here: $(head -c 100 "$tmp/e"))"; done
fi

# the profile table: finite everywhere, A = 0 included (h' at x = 1)
for g in 2d axi; do
  for y in 90 60; do
    rm -f "$tmp/p"
    "$SOFTDROP" solve --geometry $g --young $y --width 0 --softness 0.1 --tol 1e-5 --profile "$tmp/p" >/dev/null 2>"$tmp/e"
    rc=$?
    { [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && r=$("$READ" profile "$tmp/p") && ok "profile $g young $y A = 0: $r" ||
      bad "profile $g young $y A = 0: rc=$rc $r $(cat "$tmp/e")"
  done
done
# the Fourier method's profile: the half-space, a layer on the grid and a
# thick one split off it; the real-space one on thin and thick layers
for m in fft bie; do for T in half 0.01 100; do
  rm -f "$tmp/p"
  layer=""
  [ "$T" = half ] || layer="--thickness $T"
  "$SOFTDROP" solve --method $m $layer --width 1e-2 --softness 0.1 --tol 1e-6 --profile "$tmp/p" >/dev/null 2>"$tmp/e"
  rc=$?
  { [ $rc -eq 0 ] || [ $rc -eq 1 ]; } && r=$("$READ" profile "$tmp/p") && ok "profile $m T = $T: $r" ||
    bad "profile $m T = $T: rc=$rc $r $(cat "$tmp/e")"
done; done
echo "$pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
