#!/usr/bin/env bash
# The calibration end to end on the coarse loose case: each evaluation is a
# run with the simplex's values and the misfit its checks give, the fitted
# spec generates a case, the other packing is run with the spec's and the
# fitted values, and the same command again replays every run done.
# Usage: calibrate_campaign_test.sh <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
out=$2/calibrate-campaign
rm -rf "$out"
args=(campaign calibrate --out "$out" --packing loose --experiments "$1" --parameters b K --evaluations 3
      --end 0.66 --other-end 0.2 --cell-size 0.006 --set geometry.tank_height=0.108)
collapse "${args[@]}" > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
for f in calibration-loose.md calibration-loose.html calibration-loose.png calibrated-loose.ini; do
    [ -s "$out/$f" ] || { echo "missing $f"; ls "$out"; exit 1; }
done
ls -d "$out"/runs/eval0000 "$out"/runs/eval0002 "$out"/runs/check-dense-base "$out"/runs/check-dense-fitted > /dev/null
# The first evaluation is the spec's values; its misfit is the front RMS
# plus the profile RMS that validate reports for its run
grep -Eq '^model\.b = 2$' "$out/runs/eval0000/case-spec.ini" || { grep 'model.b' "$out/runs/eval0000/case-spec.ini"; exit 1; }
collapse validate "$out/runs/eval0000" --packing loose --experiments "$1" > "$out.validate" 2>&1 || true
expected=$(awk '$1 == "front_rms" || $1 == "profile_rms@0.66" { sum += $4; n++ } END { if (n == 2) print sum }' "$out.validate")
[ -n "$expected" ] || { cat "$out.validate"; exit 1; }
misfit=$(awk -F'|' '$2 ~ /^ 0/ { gsub(/ /, "", $5); print $5 }' "$out/calibration-loose.md")
check "the first evaluation's misfit" "$misfit" near "$expected:0.011"
# The fitted spec is a spec
generate_case "$out/calibrated-loose.ini" "$out/fitted-case"
cp "$out/calibration-loose.md" "$out/first.md"
collapse "${args[@]}" > "$out.again.log" 2>&1 || { tail -30 "$out.again.log"; exit 1; }
[ "$(grep -c ': done already' "$out.again.log")" -eq 5 ] || { cat "$out.again.log"; exit 1; }
cmp -s "$out/calibration-loose.md" "$out/first.md" || { diff "$out/first.md" "$out/calibration-loose.md"; exit 1; }
echo "calibration end to end and replayed: ok"
