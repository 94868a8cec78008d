#!/bin/sh
# test_fuzz_corpus.sh: replay the fuzzing corpus through the parsers (a
# found crash becomes a file in tests/fuzz_corpus and is replayed here).
dir=$(dirname "$0")
exec "${FUZZ_REGRESS:-./tests/fuzz_regress}" "$dir"/fuzz_corpus/*
