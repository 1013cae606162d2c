#!/usr/bin/env bash
# Case 3 (dense column, c_i = 0.58) on a coarse 5 mm grid for its first
# 0.1 s: the column dilates (c_max falls, Fig. 8b), the pore pressure
# inside it turns strongly negative (Fig. 12), it stays put (H, L near their
# initial values), and solid mass is conserved.
# Usage: dense_smoke_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/lib.sh"
case_dir=$2/dense5mm
generate_case "$1" "$case_dir" --set cell_size=0.005 --set time.end=0.1 --set write_interval=0.1
mesh_case "$case_dir"
run_solver "$case_dir"

mass=$(grep "Solid mass relative change" "$case_dir/log.solver" | tail -1 | awk '{print ($NF < 0 ? -$NF : $NF)}')
check "relative solid mass change" "$mass" lt 1e-5
check "c_max below c_i [-]" "$(diagnostics_column "$case_dir" c_max)" lt 0.578
check "p_d minimum [Pa]" "$(diagnostics_column "$case_dir" pd_min)" lt -1000
# Initial contour on this grid: top cell centre 3.75 cm, front centre 5.75 cm
check "H(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" gt 0.037
check "L(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" lt 0.059
