#!/bin/sh
# gen.sh: the man page from the program's own --help texts, so that the two
# never drift apart.  usage: gen.sh SOFTDROP VERSION > softdrop.1
sd=$1; v=$2
esc() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/"; }
cat <<EOT
.TH SOFTDROP 1 "" "softdrop $v" "User Commands"
.SH NAME
softdrop \- liquid drops on soft elastic solids: deflection and contact angles
.SH SYNOPSIS
.B softdrop
.I COMMAND
[options]
.SH DESCRIPTION
.nf
EOT
"$sd" --help | esc
for c in solve sweep validate bench; do
  echo ".SH \"$(echo $c | tr a-z A-Z)\""
  "$sd" $c --help | esc
done
cat <<EOT
.fi
.SH "EXIT STATUS"
.TP
.B 0
success.
.TP
.B 1
the error estimate exceeds \-\-tol (the numbers are still printed, with a
warning on stderr), a solve failed or memory ran out; for sweep, any scene
did so (its row says which); for validate, the methods disagree beyond
their estimates or one missed \-\-tol.
.TP
.B 2
bad input: one line on stderr naming the option and its allowed range,
nothing on stdout, no file written.
.TP
.B 128+N
sweep stopped by signal N (SIGINT, SIGTERM, SIGHUP) after finishing the scenes
already running; their rows are in the table.
.SH UNITS
Lengths in units of R (the drop half-width, or its contact radius for
\-\-geometry axi), energies in units of gamma R (gamma R^2 axisymmetric),
angles in degrees.  S = gamma/(E R), C = gamma/gamma_s, A = a/R; the
elastocapillary length is 3 gamma_s/(2E), i.e. 3S/(2C) in units of R.
.SH "SEE ALSO"
doc/model.md (the equations, units, angles and energies, and measured
facts), doc/interface.md (options, JSON keys, exit codes), README.md and
doc/design.md in the softdrop source tree.
EOT
