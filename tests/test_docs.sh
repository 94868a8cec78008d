#!/bin/sh
# test_docs.sh: the documentation stands alone.  README.md, doc/*.md, the
# --help texts and the man page name no document outside the tree and say
# nothing about how the project was made; every option the parser accepts
# is in --help, and every option of --help is in the man page.
SOFTDROP=${SOFTDROP:-./src/softdrop}
srcdir=${srcdir:-.}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0 skip=0
ok() { pass=$((pass + 1)); echo "ok  : $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }

# the help texts, one file
: >"$tmp/help"
"$SOFTDROP" --help >>"$tmp/help" 2>&1
for c in solve sweep validate bench; do
  "$SOFTDROP" $c --help >>"$tmp/help" 2>&1
done
[ -s "$tmp/help" ] && ok "help texts printed" || bad "no help text from $SOFTDROP"

# the man page: the one the build made next to src/, else made here
man="$(dirname "$SOFTDROP")/../softdrop.1"
if [ ! -s "$man" ]; then
  man="$tmp/softdrop.1"
  sh "$srcdir/man/gen.sh" "$SOFTDROP" test >"$man"
fi
[ -s "$man" ] && ok "man page found" || bad "no man page"

# words that would point outside the tree or at the making of it
# (case-insensitive, whole words).  Allowed uses: none at present; list
# any here as "file:text" with a reason if one becomes necessary.
# (doc/model.md and doc/interface.md are the tree's own and allowed)
forbidden='(?<!doc/)\b(MODEL|NUMERICS|INTERFACE|STYLE)\.md\b|\bissues?\b|\bsessions?\b'
allowed=''
echo "the issue" | grep -q -i -P "$forbidden" && ok "grep -P works" ||
  bad "grep -P does not work here: the word check would see nothing"
for f in "$srcdir/README.md" "$srcdir"/doc/*.md "$tmp/help" "$man"; do
  name=$(basename "$f")
  hits=$(grep -n -i -P "$forbidden" "$f" 2>/dev/null)
  if [ -n "$allowed" ] && [ -n "$hits" ]; then
    hits=$(printf '%s\n' "$hits" | grep -v -F -e "$allowed")
  fi
  if [ -z "$hits" ]; then
    ok "$name names no outside document, issue or session"
  else
    bad "$name: $(printf '%s' "$hits" | head -3 | tr '\n' ' ')"
  fi
done

# README's and design.md's links into the tree exist
for f in "$srcdir/README.md" "$srcdir"/doc/*.md; do
  for p in $(grep -o -E '`(doc|man|data|bench|tests|src)/[A-Za-z0-9_./-]+`' "$f" | tr -d '`' | sort -u); do
    case $p in *.tsv|*.png) [ -e "$srcdir/$p" ] || [ -e "$p" ] || continue ;; esac
    [ -e "$srcdir/$p" ] || [ -e "$srcdir/$p.c" ] || [ -e "$srcdir/$p.sh" ] && ok "$(basename "$f") names $p, which exists" ||
      bad "$(basename "$f") names $p, which is not in the tree"
  done
done

# every option the parser knows is in --help (scene keys from options.c,
# the sweep and validate options from their parsers)
keys=$(sed -n '/known_keys\[\] = {/,/NULL}/p' "$srcdir/src/cli/options.c" |
       grep -o '"[a-z-]*"' | tr -d '"')
more=$(grep -h -o 'strcmp([a-z]*\[*[a-z]*\]*, "--[a-z-]*")' "$srcdir/src/cli/sweep.c" "$srcdir/src/cli/validate.c" |
       grep -o -- '--[a-z-]*' | sed 's/^--//')
[ -n "$keys" ] && ok "option table read from options.c" || bad "no option table in options.c"
for k in $keys $more; do
  grep -q -- "--$k\b" "$tmp/help" && ok "--$k is in --help" || bad "--$k is accepted but not in --help"
done

# every option of --help is in the man page
for k in $(grep -o -E -- '--[a-z][a-z-]*' "$tmp/help" | sort -u); do
  grep -q -- "$k" "$man" && ok "$k is in the man page" || bad "$k is in --help but not in the man page"
done

# the man page has the sections a user looks for
for s in NAME SYNOPSIS DESCRIPTION "EXIT STATUS" "SEE ALSO"; do
  grep -q "^\.SH \"*$s" "$man" && ok "man page has $s" || bad "man page lacks $s"
done

echo "$pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
