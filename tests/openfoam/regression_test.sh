#!/usr/bin/env bash
# CI regression: Case 2 on a coarse 5 mm grid to 0.66 s, checked by
# `collapse validate` against the paper's runout and the digitized
# experiments with stated tolerances, and pinned to the values this solver
# gave when they were recorded, so that a change in the numerics shows.
#
# Stated tolerances: solid mass 1e-5 (the paper's figure); L(c = 0.5) at
# 0.66 s within 25 % of the paper's 11.1 cm: the 5 mm grid is known to fall
# 20 % short (docs/numerics.md; 2 mm: 7 % long). Pins (recorded at 5 mm with
# vanLeer01 on c and GAMG on p_rgh, docs/numerics.md): H 1.99 cm, L 8.86 cm
# within 2 % (they were 1.50 and 8.18 with upwind c).
# Usage: regression_test.sh <case2-loose spec> <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/lib.sh"
case_dir=$3/regression5mm
generate_case "$1" "$case_dir" --set cell_size=0.005 --set time.end=0.66
mesh_case "$case_dir"
run_solver "$case_dir"

collapse validate "$case_dir" --packing loose --experiments "$2" \
    --tolerance mass=1e-5 --tolerance paper_L=0.25
check "pinned H(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" near "0.01991:0.02"
check "pinned L(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" near "0.0886:0.02"
