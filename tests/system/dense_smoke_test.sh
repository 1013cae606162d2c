#!/usr/bin/env bash
# Case 3 (dense column, c_i = 0.58) on the 2 mm grid for its first 0.5 s
# (about 60 s of wall time): the column dilates, c_max falling from 0.58 to
# about 0.565 (Fig. 8b), and no packed row is pushed towards c_c on the way
# (without the maxDeltaC step limit the top row reached c_c = 0.585 within
# 0.015 s with 3 outer correctors, docs/numerics.md, "Time step"); the
# pore pressure inside it is strongly negative, of the order of ten times
# the loose case's maximum of some 200 Pa (Fig. 12); it stays put (H, L
# near their initial values); solid mass is conserved.
# Usage: dense_smoke_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/dense2mm
generate_case "$1" "$case_dir" --set time.end=0.5 --set write_interval=0.5
mesh_case "$case_dir"
run_solver "$case_dir"

mass=$(solid_mass_change "$case_dir")
check "relative solid mass change" "$mass" lt 1e-5
check "largest c after any solid mass solve [-]" "$(max_solid_fraction "$case_dir")" lt 0.581
c_early=$(diagnostics_column "$case_dir" c_max 0.1)
c_late=$(diagnostics_column "$case_dir" c_max)
check "c_max at 0.1 s below c_i [-]" "$c_early" lt 0.579
check "c_max falls from 0.1 s to 0.5 s [-]" "$c_late" lt "$c_early"
check "c_max at 0.5 s near Fig. 8b's 0.565 [-]" "$c_late" near "0.565:0.005"
check "p_d minimum at 0.5 s [Pa]" "$(diagnostics_column "$case_dir" pd_min)" lt -2000
check "bed p_d under the column at 0.5 s [Pa]" "$(diagnostics_column "$case_dir" 'pd_bed(x=0.02)')" lt -1000
# Initial contour on this grid: top cell centre 4.1 cm, front centre 5.9 cm
check "H(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" gt 0.040
check "L(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" lt 0.0625
