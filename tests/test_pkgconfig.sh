#!/bin/sh
# test_pkgconfig.sh: a C program that includes only softdrop.h (tests/example.c)
# compiles and links through softdrop.pc, against the shared library
# (pkg-config --libs) and against the static one alone (--static --libs),
# and runs.  Uses the uninstalled softdrop-uninstalled.pc of the build
# tree; the header is copied alone into an include directory, so that the
# program sees nothing but the installed header.
top_builddir=${top_builddir:-.}
top_srcdir=${top_srcdir:-.}
CC=${CC:-cc}
PKG_CONFIG=${PKG_CONFIG:-pkg-config}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0 skip=0
ok() { pass=$((pass + 1)); echo "ok  : $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }

PKG_CONFIG_PATH=$top_builddir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
export PKG_CONFIG_PATH
libs=$top_builddir/src/.libs
mkdir -p "$tmp/include" "$tmp/static"
cp "$top_srcdir/src/softdrop.h" "$tmp/include/"
ln -s "$(cd "$libs" && pwd)/libsoftdrop.a" "$tmp/static/libsoftdrop.a"

if ! $PKG_CONFIG --exists softdrop; then
  bad "pkg-config does not find softdrop in $top_builddir: $($PKG_CONFIG --print-errors --exists softdrop 2>&1)"
  echo "$pass passed, $fail failed, $skip skipped"
  exit 1
fi
pc="$PKG_CONFIG --define-variable=includedir=$tmp/include"
cflags=$($pc --cflags softdrop)
case "$cflags" in *"$tmp/include"*) ok "--cflags names the include directory ($cflags)" ;;
  *) bad "--cflags does not name the include directory: $cflags" ;; esac

needed() { readelf -d "$1" 2>/dev/null | grep NEEDED; }

# shared: --libs alone, the program needs libsoftdrop.so.N at run time
if $CC $CFLAGS $cflags "$top_srcdir/tests/example.c" $LDFLAGS $($pc --libs softdrop) \
     -o "$tmp/ex_shared" 2>"$tmp/err"; then
  ok "links with pkg-config --libs softdrop ($($pc --libs softdrop))"
  if needed "$tmp/ex_shared" | grep -q 'libsoftdrop\.so\.[0-9]'; then
    ok "the program needs the versioned shared library ($(needed "$tmp/ex_shared" | grep -o 'libsoftdrop[^]]*'))"
  else
    bad "the program does not need libsoftdrop.so.N: $(needed "$tmp/ex_shared")"
  fi
  if LD_LIBRARY_PATH=$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$tmp/ex_shared" >"$tmp/out" 2>&1; then
    ok "the shared-linked example runs and succeeds: $(cat "$tmp/out")"
  else
    bad "the shared-linked example fails: $(cat "$tmp/out")"
  fi
else
  bad "does not link with pkg-config --libs: $(cat "$tmp/err")"
fi

# static: only libsoftdrop.a in libdir, --static --libs must bring the rest
spc="$pc --define-variable=libdir=$tmp/static"
if $CC $CFLAGS $cflags "$top_srcdir/tests/example.c" $LDFLAGS $($spc --static --libs softdrop) \
     -o "$tmp/ex_static" 2>"$tmp/err"; then
  ok "links statically with pkg-config --static --libs softdrop ($($spc --static --libs softdrop))"
  if needed "$tmp/ex_static" | grep -q libsoftdrop; then
    bad "the static link still needs the shared library"
  else
    ok "the statically linked program does not need libsoftdrop.so"
  fi
  if "$tmp/ex_static" >"$tmp/out" 2>&1; then
    ok "the static example runs and succeeds: $(cat "$tmp/out")"
  else
    bad "the static example fails: $(cat "$tmp/out")"
  fi
else
  bad "does not link with pkg-config --static --libs: $(cat "$tmp/err")"
fi

echo "$pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
