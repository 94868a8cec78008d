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
echo ".fi"
