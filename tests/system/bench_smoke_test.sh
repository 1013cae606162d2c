#!/usr/bin/env bash
# `collapse bench` end to end on a tiny grid: both solvers run serially and
# on 2 ranks from the same case, and the table has every row and the ratio
# lines; `collapse bench --to-solution` runs both long cases and tabulates
# what each cost and reached. No timing is asserted: the figures are for
# people, run on purpose.
# Usage: bench_smoke_test.sh <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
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

# --to-solution: both long cases on one grid, one after the other and side
# by side; each row holds the run's own steps and its H and L at the end.
# A --set reaches every case the bench runs (side by side: the quiet outer
# correctors off, where the specs have 1).
for mode in sequential side-by-side; do
    extra=(); [ "$mode" = side-by-side ] && extra=(--side-by-side --set time.quiet_outer_correctors=0)
    dir=$work/to-solution-$mode
    collapse bench --to-solution --cell-size 0.01 --loose-time 0.02 --dense-time 0.02 --ranks 1 \
        "${extra[@]}" --out "$dir" > "$dir.out" 2>&1 || { cat "$dir.out"; exit 1; }
    cat "$dir/to-solution.txt"
    for name in case2-loose case3-dense; do
        run=$dir/$name-1rank
        row=$(grep -E "^$name +300 +1 +0.02 " "$dir/to-solution.txt") || { echo "no row for $name"; exit 1; }
        steps=$(grep -c '^Time = ' "$run/log.solver")
        check "$name steps ($mode)" "$(echo "$row" | awk '{ print $5 }')" near "$steps:0"
        L=$(tail -1 "$run/postProcessing/collapse/0/collapseDiagnostics.dat" | awk '{ printf "%.2f", 100 * $3 }')
        check "$name L at the end ($mode)" "$(echo "$row" | awk '{ print $10 }')" near "$L:0.005"
        quiet=$(awk '$1 == "nQuietOuterCorrectors" { print $2 + 0 }' "$run/system/fvSolution")
        check "$name quiet outer correctors ($mode)" "${quiet:-0}" near "$([ "$mode" = side-by-side ] && echo 0 || echo 1):0"
    done
done
grep -q "(the runs side by side, at the same time)" "$work/to-solution-side-by-side/to-solution.txt" \
    || { echo "the side-by-side table does not say so"; exit 1; }
