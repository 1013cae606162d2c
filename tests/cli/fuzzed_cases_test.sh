#!/usr/bin/env bash
# The spec fuzzer's written cases (tools.SpecFuzz.*: the mutations that
# `collapse generate` accepts) are cases OpenFOAM reads: every dictionary
# of each parses with foamDictionary.
# Usage: fuzzed_cases_test.sh <tools_tests binary> <work dir>
set -euo pipefail
work=$2/fuzzed-cases
rm -rf "$work"
GC_SPEC_FUZZ_DIR=$work "$1" --gtest_filter='SpecFuzz.*' > "$work.log" 2>&1 || { tail -30 "$work.log"; exit 1; }
cases=0
for dir in "$work"/case*/; do
    cases=$((cases + 1))
    for dict in "$dir"system/* "$dir"constant/* "$dir"0/*; do
        [ -f "$dict" ] || continue
        foamDictionary -keywords "$dict" > /dev/null 2> "$work/foamDictionary.err" \
            || { echo "foamDictionary cannot parse $dict:"; cat "$work/foamDictionary.err"; exit 1; }
    done
done
[ "$cases" -gt 10 ] || { echo "only $cases fuzzed cases written"; exit 1; }
echo "the $cases fuzzed cases that were written parse: ok"
