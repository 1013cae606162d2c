#!/usr/bin/env bash
# A uniform suspension, c = 0.01, settling in a closed 2 cm x 10 cm column
# (slip side walls: 1-D) with the RZ model. Against values computed by hand
# from Eqs. (18)-(23) (fixed point of w = (1-c)^2 (rho_s - rho_f) g tau_p / rho_s
# with tau_p of Eq. (23) at Re_p = |u_f - u_s| d / nu_f):
#   solid velocity  -3.19503e-3 m/s (= w_s (1 - c)^4.65 within 0.05%)
#   zero mixture flux: u_f = -c u_s / (1 - c)
#   the suspension's weight on the pore pressure: dp_d/dy = c (rho_s - rho_f) g,
#   14.33 Pa between the bed cell centre and the reference 9.8 cm above it
#   solid mass unchanged
# Usage: settling_test.sh <source case> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/settling
copy_case "$1" "$case_dir"
mesh_case "$case_dir"
run_solver "$case_dir"

middle=255   # cell (5, 25) of 10 x 50: mid-height, away from both ends
us=$(vector_component "$case_dir/0.05/Us" $middle 2)
uf=$(vector_component "$case_dir/0.05/Uf" $middle 2)
check "solid settling velocity [m/s]" "$us" near "-3.19503e-3:0.005"
check "fluid return velocity [m/s]" "$uf" near "$(awk -v u="$us" 'BEGIN{print -0.01*u/0.99}'):0.005"
check "bed pore pressure p_d [Pa]" "$(diagnostics_column "$case_dir" 'pd_bed(x=0.01)')" near "14.33:0.01"
mass=$(solid_mass_change "$case_dir")
check "relative solid mass change" "$mass" lt 1e-10
