#!/usr/bin/env bash
# The grid campaign end to end on three coarse grids of the loose case: the
# table holds each run's own diagnostics at 0.66 s (a front and the share of
# the grains shed beyond 6.5 cm), the estimate and the figure are written,
# and the same command again redoes nothing.
# Usage: grid_campaign_test.sh <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
out=$1/grid-campaign
rm -rf "$out"
args=(campaign grid --out "$out" --packing loose --cell-sizes 0.012 0.006 0.004
      --set geometry.tank_height=0.108)
collapse "${args[@]}" > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
for f in grid-loose.md grid-loose.html grid-loose.png grid-loose.csv; do
    [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
# The 6 mm row against the run's diagnostics at 0.66 s (L of c = 0.5, in cm)
diagnostics=$out/runs/cell_size_0.006/postProcessing/collapse/0/collapseDiagnostics.dat
expected=$(awk '$1 == "0.66" { printf "%.3f", 100 * $3 }' "$diagnostics")
row=$(grep '^| 6 | 900 |' "$out/grid-loose.md") || { cat "$out/grid-loose.md"; exit 1; }
check "L(c=0.5) of the 6 mm row" "$(echo "$row" | awk -F'|' '{ gsub(/ /, "", $5); print $5 }')" near "$expected:0.0005"
# and its share of the grains shed beyond 6.5 cm, the diagnostics' last column
grep -q 'solid_beyond(x=0.065)[[:space:]]*$' "$diagnostics" || { head -3 "$diagnostics"; exit 1; }
shed=$(awk '$1 == "0.66" { printf "%.1f", 100 * $NF }' "$diagnostics")
check "shed share of the 6 mm row" "$(echo "$row" | awk -F'|' '{ gsub(/ /, "", $9); print $9 }')" near "$shed:0.01"
check_study_page_and_rerun "$out/grid-loose.md" "cell_size_0.012 cell_size_0.006 cell_size_0.004" "${args[@]}"
echo "grid campaign end to end and resumed: ok"
