#!/usr/bin/env bash
# Stiff prepared contacts (settled_contacts.stiff_onset, docs/physics.md):
# Case 3's column on the paper's 1 mm grid for its first 0.15 s (about a
# minute), with shear dilation and the face-zone compression of the long
# runs. Its contacts carry its weight by a compression of about 1e-5, so
# the c p_se of two neighbouring cells is no one function of c and their
# secant can take any sign; with the secant as the face stiffness this run
# stopped at 0.097 s on c > c_c (on 2 ranks). Here no row compacts, the
# column keeps its packing and its top (Eq. (13) from c_o would dilate it
# to 0.565 by 0.5 s, dense_smoke_test.sh), its bed is under suction, and
# solid mass is conserved.
# Usage: stiff_onset_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/stiff-onset
prepared_column "$1" "$case_dir" --set mesh.cell_size=0.001 --set time.end=0.15 --set write_interval=0.15
run_solver "$case_dir"

check "relative solid mass change" "$(solid_mass_change "$case_dir")" lt 1e-5
check "largest c after any solid mass solve [-]" "$(max_solid_fraction "$case_dir")" lt 0.5805
check "c_max at 0.15 s [-]" "$(diagnostics_column "$case_dir" c_max)" gt 0.5795
# Top cell centre 4.15 cm, front cell centre 5.95 cm on this grid
check "H(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" gt 0.0415
check "L(c=0.5) [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" lt 0.061
check "bed p_d under the column [Pa]" "$(diagnostics_column "$case_dir" 'pd_bed(x=0.02)')" lt -50
