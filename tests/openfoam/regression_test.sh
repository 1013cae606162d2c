#!/usr/bin/env bash
# CI regression: Case 2 on a coarse 5 mm grid to 0.66 s, checked by
# `collapse validate` against the paper's runout and the digitized
# experiments with stated tolerances, and pinned to the values this solver
# gave when they were recorded, so that a change in the numerics shows.
#
# Stated tolerances: solid mass 1e-5 (the paper's figure); L(c = 0.5) at
# 0.66 s within 30 % of the paper's 11.1 cm: the 5 mm grid is known to fall
# 26 % short (docs/numerics.md; 2 mm: 8.7 %). Pins (recorded at 5 mm with
# the solver of this commit's docs/numerics.md): H 1.50 cm, L 8.18 cm within 2 %.
# Usage: regression_test.sh <case2-loose spec> <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/lib.sh"
case_dir=$3/regression5mm
generate_case "$1" "$case_dir" --set cell_size=0.005 --set time.end=0.66
mesh_case "$case_dir"
run_solver "$case_dir"

collapse validate "$case_dir" --packing loose --experiments "$2" \
    --tolerance mass=1e-5 --tolerance paper_L=0.30
check "pinned H(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" near "0.01500:0.02"
check "pinned L(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" near "0.0818:0.02"
