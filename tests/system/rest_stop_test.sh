#!/usr/bin/env bash
# time.rest_window ends a run once its deposit is at rest, and not before.
# The dry static pile that holds (pile_at_rest_test.sh: eta_1 = 0.7,
# nu_max = 100, 5 mm) asked to run to 0.5 s with a window of 0.05 s ends,
# its fields written, as soon as its fronts have stood that long; the
# loose column's collapse (Case 2 on the same grid) runs to its end.
# Usage: rest_stop_test.sh <static-pile spec> <work dir> <loose spec>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
rest=(--set time.rest_window=0.05 --set time.rest_distance=5e-4 --set cell_size=0.005
      --set regularisation.nu_max=100 --set write_interval=0.5)

holding=$2/rest-holding
generate_case "$1" "$holding" "${rest[@]}" --set model.eta_1=0.7 --set model.eta_2=1.0 --set time.end=0.5
mesh_case "$holding"
run_solver "$holding"
grep -q "the deposit is at rest" "$holding/log.solver" || { echo "no rest in the log"; exit 1; }
ended=$(latest_time "$holding")
check "end of the pile at rest [s]" "$ended" lt 0.1
check "  one window after the first row" "$ended" gt 0.055

collapsing=$2/rest-collapsing
generate_case "$3" "$collapsing" "${rest[@]}" --set time.end=0.2 --set write_interval=0.2
mesh_case "$collapsing"
run_solver "$collapsing"
if grep -q "the deposit is at rest" "$collapsing/log.solver"; then echo "a collapse taken for at rest"; exit 1; fi
check "end of the collapse [s]" "$(latest_time "$collapsing")" near 0.2:1e-6
