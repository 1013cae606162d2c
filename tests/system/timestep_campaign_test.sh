#!/usr/bin/env bash
# The time-step campaign end to end on the coarse loose case at three steps
# and one replicate of the finest: each level's limits are the base spec's
# scaled with its step, the table holds each run's own diagnostics at the
# report time and its step count, the replicate is the finest level with
# its pressure solves ten times tighter and the page sets the two finest
# levels' change against the replicates' spread, the estimate and the
# figure are written, and the same command again redoes nothing.
# Usage: timestep_campaign_test.sh <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
out=$1/timestep-campaign
rm -rf "$out"
args=(campaign timestep --out "$out" --packing loose --steps 0.004 0.002 0.001 --time 0.2
      --set mesh.cell_size=0.006 --set geometry.tank_height=0.108 --replicates 1)
collapse "${args[@]}" > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
for f in timestep-loose.md timestep-loose.html timestep-loose.png timestep-loose.csv; do
    [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
# The 2 ms level: its limits are half of the spec's (cap 1e-3 s, max_co 0.1,
# max_delta_c 5e-4, quiet_delta_c 5e-5) times 4
control=$out/runs/max_delta_t_0.002/system/controlDict
for entry in "maxDeltaT 0.002" "maxCo 0.2" "maxCoDense 0.2" "maxDeltaC 0.001"; do
    grep -Eq "^${entry% *} +${entry#* };" "$control" || { echo "no '$entry;' in $control"; grep -E '^max' "$control"; exit 1; }
done
grep -Eq "^time.quiet_delta_c = 0.0001$" "$out/runs/max_delta_t_0.002/case-spec.ini" \
    || { echo "quiet_delta_c not scaled with the step"; grep quiet "$out/runs/max_delta_t_0.002/case-spec.ini"; exit 1; }
# its row against the run's diagnostics at 0.2 s (L of c = 0.5, in cm) and
# the steps in its log
run=$out/runs/max_delta_t_0.002
expected=$(awk '$1 == "0.2" { printf "%.3f", 100 * $3 }' "$run/postProcessing/collapse/0/collapseDiagnostics.dat")
steps=$(grep -c '^Time = ' "$run/log.solver")
row=$(grep "^| 2 | $steps |" "$out/timestep-loose.md") || { cat "$out/timestep-loose.md"; exit 1; }
check "L(c=0.5) of the 2 ms row" "$(echo "$row" | awk -F'|' '{ gsub(/ /, "", $5); print $5 }')" near "$expected:0.0005"
# Each level takes more steps than the one above it: a step above 2 ms can
# land on the diagnostics' 0.01 s (a step may grow past 0.01/5 s)
fine=$(grep -c '^Time = ' "$out/runs/max_delta_t_0.001/log.solver")
coarse=$(grep -c '^Time = ' "$out/runs/max_delta_t_0.004/log.solver")
[ "$fine" -gt "$steps" ] && [ "$steps" -gt "$coarse" ] \
    || { echo "steps taken at 1, 2, 4 ms: $fine, $steps, $coarse"; exit 1; }
# The replicate: the finest level's limits, its pressure solves ten times
# tighter; its row holds its own L and the verdict row the two finest
# levels' change against the spread of the finest and its replicate
replica=$out/runs/max_delta_t_0.001-replicate-1
grep -q "tolerance 1e-09; relTol 0.01;" "$replica/system/fvSolution" \
    || { grep p_rgh "$replica/system/fvSolution"; exit 1; }
cmp -s <(grep -E '^max' "$replica/system/controlDict") <(grep -E '^max' "$out/runs/max_delta_t_0.001/system/controlDict") \
    || { echo "the replicate's step limits are not the finest level's"; exit 1; }
expected=$(awk '$1 == "0.2" { printf "%.3f", 100 * $3 }' "$replica/postProcessing/collapse/0/collapseDiagnostics.dat")
row=$(grep "^| max_delta_t_0.001-replicate-1 | 1e-09 |" "$out/timestep-loose.md") || { cat "$out/timestep-loose.md"; exit 1; }
check "L(c=0.5) of the replicate's row" "$(echo "$row" | awk -F'|' '{ gsub(/ /, "", $5); print $5 }')" near "$expected:0.0005"
grep -Eq '^\| L \(c = 0.5\) \[cm\] \| [0-9.]+ \| [0-9.]+ \| ([0-9.e+]+ times the scatter|within the scatter \([0-9.e-]+ of it\)|no scatter: the replicates agree) \|$' "$out/timestep-loose.md" \
    || { cat "$out/timestep-loose.md"; exit 1; }
check_study_page_and_rerun "$out/timestep-loose.md" \
    "max_delta_t_0.004 max_delta_t_0.002 max_delta_t_0.001 max_delta_t_0.001-replicate-1" "${args[@]}"
echo "time-step campaign end to end and resumed: ok"
