#!/bin/sh
# test_python.sh: runs tests/test_python.py (the Python module against the
# CLI) with the build tree's module and shared library; skipped, and
# counted as skipped, where python3 or numpy is missing.
top_builddir=${top_builddir:-.}
top_srcdir=${top_srcdir:-.}
PY=${PYTHON:-python3}
if [ -z "$PY" ] || [ "$PY" = : ] || ! command -v "$PY" >/dev/null 2>&1; then
  echo "skip: no python3 (configure found none)"; echo "0 passed, 0 failed, 1 skipped"; exit 77
fi
if ! "$PY" -c 'import numpy' 2>/dev/null; then
  echo "skip: $PY has no numpy (Debian: python3-numpy)"; echo "0 passed, 0 failed, 1 skipped"; exit 77
fi
lib=$(cd "$top_builddir/src/.libs" && pwd)/libsoftdrop.so
SOFTDROP_LIBRARY=$lib
PYTHONPATH=$(cd "$top_builddir/python" && pwd)${PYTHONPATH:+:$PYTHONPATH}
export SOFTDROP_LIBRARY PYTHONPATH
# a library built with the sanitizers needs their run-time loaded first
# (python itself is not instrumented; its own allocations are no leaks of ours)
san=$(readelf -d "$lib" 2>/dev/null | sed -n 's/.*Shared library: \[\(lib[a-z]*san\.so[.0-9]*\)\].*/\1/p' | tr '\n' ' ')
if [ -n "$san" ]; then
  pre=
  for s in $san; do pre="$pre $(${CC:-cc} -print-file-name="$s")"; done
  LD_PRELOAD="$pre"; export LD_PRELOAD
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"; export ASAN_OPTIONS
  echo "sanitizer run-time preloaded:$pre"
fi
exec "$PY" -B "$top_srcdir/tests/test_python.py"
