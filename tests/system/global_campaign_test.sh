#!/usr/bin/env bash
# The Morris and Sobol campaigns end to end on the coarse loose case over
# two factors: the plan's runs are written with the sampled values, each
# sample's row holds its run's own diagnostics, the pages and figures are
# written, and the same command again redoes nothing.
# Usage: global_campaign_test.sh <reference data dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
out=$2/global-campaign
rm -rf "$out"
common=(--packing loose --parameters b K --time 0.1 --cell-size 0.006 --set geometry.tank_height=0.108)
morris=(campaign morris --out "$out/morris" --trajectories 2 "${common[@]}")
collapse "${morris[@]}" > "$out.morris.log" 2>&1 || { tail -30 "$out.morris.log"; exit 1; }
for f in morris-loose.md morris-loose.html morris-loose.png morris-samples.csv; do
    [ -s "$out/morris/$f" ] || { echo "missing morris $f"; exit 1; }
done
# 2 trajectories of 3 runs; each sample's b and K are in its case, and its
# L (c = 0.5) is its run's at 0.1 s
[ "$(ls "$out/morris/runs" | wc -l)" -eq 6 ] || { ls "$out/morris/runs"; exit 1; }
row=$(sed -n 5p "$out/morris/morris-samples.csv")   # header, then sample 3
b=$(echo "$row" | cut -d, -f1); K=$(echo "$row" | cut -d, -f2); L=$(echo "$row" | cut -d, -f4)
props=$out/morris/runs/morris0003/constant/granularProperties
grep -Eq "(^| )b $b;" "$props" || { echo "b = $b not in $props"; grep -E " b " "$props"; exit 1; }
grep -Eq "(^| )K $K;" "$props" || { echo "K = $K not in $props"; grep -E " K " "$props"; exit 1; }
expected=$(awk '$1 == "0.1" { printf "%.6f", 100 * $3 }' "$out/morris/runs/morris0003/postProcessing/collapse/0/collapseDiagnostics.dat")
check "L(c=0.5) of sample 3" "$L" near "$expected:1e-6"
grep -q '^| b | ' "$out/morris/morris-loose.md" && grep -q "the paper's L range, one at a time | its rank |" "$out/morris/morris-loose.md" \
    || { cat "$out/morris/morris-loose.md"; exit 1; }

sobol=(campaign sobol --out "$out/sobol" --samples 4 "${common[@]}")
collapse "${sobol[@]}" > "$out.sobol.log" 2>&1 || { tail -30 "$out.sobol.log"; exit 1; }
[ "$(ls "$out/sobol/runs" | wc -l)" -eq 16 ] || { ls "$out/sobol/runs"; exit 1; }
for f in sobol-loose.md sobol-loose-L_c_0.5_.png sobol-loose-L-histogram.png sobol-samples.csv; do
    [ -s "$out/sobol/$f" ] || { echo "missing sobol $f"; ls "$out/sobol"; exit 1; }
done
grep -q '^| K | ' "$out/sobol/sobol-loose.md" && grep -q "^| K | [12] | 6.90 | 1 |" "$out/sobol/sobol-loose.md" \
    || { cat "$out/sobol/sobol-loose.md"; exit 1; }
# The prediction's spread: the median L over the 8 A and B samples, from their rows
median=$(sed -n '2,9p' "$out/sobol/sobol-samples.csv" | cut -d, -f4 | sort -g | sed -n 5p)  # the 5th of 8: index round(0.5 * 7)
grep -Eq "^\| L\(c=0.5\) \| [0-9.]+ \| [0-9.]+ \| $(printf '%.2f' "$median") \|" "$out/sobol/sobol-loose.md" \
    || { echo "median L $median not in the spread table"; grep -A6 'spread' "$out/sobol/sobol-loose.md"; exit 1; }
# A rerun finds every run done and writes the same page
cp "$out/morris/morris-loose.md" "$out/morris.first.md"
collapse "${morris[@]}" > "$out.rerun.log" 2>&1 || { tail -30 "$out.rerun.log"; exit 1; }
[ "$(grep -c ': done already' "$out.rerun.log")" -eq 6 ] || { cat "$out.rerun.log"; exit 1; }
cmp -s "$out/morris/morris-loose.md" "$out/morris.first.md" || { diff "$out/morris.first.md" "$out/morris/morris-loose.md"; exit 1; }
echo "global sensitivity campaigns end to end and resumed: ok"
