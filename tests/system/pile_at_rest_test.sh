#!/usr/bin/env bash
# A pile whose grid-scale edge can hold stays at rest: the dry static pile
# (cases/static-pile.ini: 3 cm high, slope 0.3, each cell at the c where
# Eq. (13) carries the weight above it) on a 5 mm grid for 0.2 s, with
# eta_1 = 0.7 and nu_max = 100. On the grid the toe ends in a block one cell
# high whose riser is pushed out with its centre's c p_se while the bed
# holds it with eta_1 times 1.5 times that (the load extrapolated to the
# bed, Eq. (17) on the bed faces): it can hold only if eta_1 > 2/3; and below
# its yield stress the pile creeps as a fluid of viscosity nu_max, which
# carries the risers' grains into the empty cells beside them
# (docs/numerics.md, "Static pile"). With both taken away, gravity, the
# elastic pressure on every face and the friction of the slope and of the
# bed must balance: the grains stay still (below 5e-5 m/s; 5.8e-6
# measured) and the front and height do not move. With the paper's eta_1 =
# 0.43 the same pile fails (grains at 0.18 m/s, L +9 mm by 0.2 s), and so
# does it with the wall cell's own viscosity on the bed (grains at 0.014
# m/s), whose stress at the toe is eta_1 times the centre's c p_se only.
# Usage: pile_at_rest_test.sh <static-pile spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/pile5mm
generate_case "$1" "$case_dir" --set model.eta_1=0.7 --set model.eta_2=1.0 \
    --set regularisation.nu_max=100 --set cell_size=0.005 --set time.end=0.2 \
    --set write_interval=0.2
mesh_case "$case_dir"
run_solver "$case_dir"

check "largest grain speed at 0.2 s [m/s]" "$(max_grain_speed "$case_dir/0.2" 0.3)" lt 5e-5
for column in 'L(c=0.5)' 'H(c=0.5)' 'L(c=0.1)'; do
    first=$(diagnostics_column "$case_dir" "$column" 0.01)
    last=$(diagnostics_column "$case_dir" "$column")
    check "change of $column over 0.2 s [m]" "$(distance "$last" "$first")" lt 5e-4
done
check "relative solid mass change" "$(solid_mass_change "$case_dir")" lt 1e-9
