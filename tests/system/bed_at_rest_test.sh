#!/usr/bin/env bash
# A submerged flat bed at rest stays at rest: the grains of Case 2 in its
# fluid, 2 cm deep, each cell at the concentration where Eq. (13) carries the
# buoyant weight above it (cases/static-pile.ini with pile_slope = 0), on a
# 5 mm grid for 0.2 s. Gravity, buoyancy (through the pore pressure) and
# the elastic pressure must balance on every face: the grains and the fluid
# stay still (below 2e-6 m/s), and the small excess pore pressure from the
# cell-wise start (the continuum lithostatic c, not the discrete one) stays
# a few per cent of the bed's buoyant weight, c (rho_s - rho_f) g h = 162
# Pa, and decays. A bed packed for the dry load instead (a buoyancy error)
# expands at 7.5e-6 m/s under -85 Pa and fails both.
# Usage: bed_at_rest_test.sh <static-pile spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/bed5mm
generate_case "$1" "$case_dir" --set pile_slope=0 --set column_height=0.02 \
    --set rho_f=1010 --set nu_f=1.2e-5 --set cell_size=0.005 --set time.end=0.2 \
    --set write_interval=0.2
mesh_case "$case_dir"
run_solver "$case_dir"

check "largest grain speed at 0.2 s [m/s]" "$(max_vector_magnitude "$case_dir/0.2/Us")" lt 2e-6
check "largest fluid speed at 0.2 s [m/s]" "$(max_vector_magnitude "$case_dir/0.2/Uf")" lt 2e-6
start=$(distance "$(diagnostics_column "$case_dir" 'pd_bed(x=0.02)' 0.01)")
end=$(distance "$(diagnostics_column "$case_dir" 'pd_bed(x=0.02)')")
check "|excess bed pore pressure| at 0.01 s [Pa]" "$start" lt 10
check "|excess bed pore pressure| at 0.2 s [Pa]" "$end" lt "$start"
check "relative solid mass change" "$(solid_mass_change "$case_dir")" lt 1e-9
