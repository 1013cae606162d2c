#!/usr/bin/env bash
# `collapse bench` end to end on a tiny grid: both solvers run serially and
# on 2 ranks from the same case, and the table has every row and the ratio
# lines. No timing is asserted: the figures are for people, run on purpose.
# Usage: bench_smoke_test.sh <work dir>
set -euo pipefail
work=$1/bench
rm -rf "$work"
collapse bench --cell-size 0.01 --time 0.01 --ranks 1,2 --out "$work" > "$work.out" 2>&1 \
    || { cat "$work.out"; tail -30 "$work"/*/log.solver; exit 1; }
table=$work/bench.txt
cat "$table"
for row in "granularTwoPhaseFoam +1 " "twoPhaseEulerFoam +1 " "granularTwoPhaseFoam +2 " "twoPhaseEulerFoam +2 "; do
    grep -Eq "^$row +300 " "$table" || { echo "no row '$row' with 300 cells"; exit 1; }
done
grep -q "ratio ours / twoPhaseEulerFoam on 1 rank:" "$table" && grep -q "on 2 ranks:" "$table" \
    || { echo "no ratio lines"; exit 1; }
# Same mesh and column for both: the reference starts from our column.
grep -q "Max(alpha.particles) = 0.553" "$work/reference-1rank/log.solver" \
    || { echo "the reference does not start from the column"; exit 1; }
grep -q "^nProcs : 2" "$work/reference-2ranks/log.solver" || { echo "reference not on 2 ranks"; exit 1; }
