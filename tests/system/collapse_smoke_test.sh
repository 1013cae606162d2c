#!/usr/bin/env bash
# Case 2 (loose column) on a coarse 5 mm grid for 0.1 s: the run finishes,
# solid mass is conserved to the paper's 1e-5, the column contracts (c_max
# rises above c_i = 0.553, Fig. 8a) with a positive excess pore pressure at
# the bed under it (Figs. 4, 7), and it starts to collapse (H falls, L grows
# from their initial 4.8 cm and 6 cm), with every step within the Courant
# and step limits (Sect. 4). Then the same case started at
# c = 0.59 > c_c must stop as diverged with a message and a non-zero status.
# Usage: collapse_smoke_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$2/loose5mm
generate_case "$1" "$case_dir" --set cell_size=0.005 --set time.end=0.1 --set write_interval=0.1
copy_case "$case_dir" "$case_dir.run"
mesh_case "$case_dir.run"
run_solver "$case_dir.run"

mass=$(solid_mass_change "$case_dir.run")
check "relative solid mass change" "$mass" lt 1e-5
check "c_max above c_i [-]" "$(diagnostics_column "$case_dir.run" c_max)" gt 0.55305
check "bed p_d under the column [Pa]" "$(diagnostics_column "$case_dir.run" 'pd_bed(x=0.02)')" gt 10
check "H(c=0.5) [m]" "$(diagnostics_column "$case_dir.run" 'H(c=0.5)')" lt 0.0475
check "L(c=0.5) [m]" "$(diagnostics_column "$case_dir.run" 'L(c=0.5)')" gt 0.0580
# The step: never above maxDeltaT (1e-3 s) nor, beyond the growth of the
# velocities within one step, above maxCo (0.1), while the diagnostics land
# on multiples of their interval (0.01 s)
check "largest time step [s]" "$(max_delta_t "$case_dir.run")" lt 1.000001e-3
check "largest Courant number [-]" "$(max_courant "$case_dir.run")" lt 0.102
check "diagnostics off their times [s]" "$(diagnostics_time_offset "$case_dir.run" 0.01)" lt 1e-9

# Divergence detection: a column denser than c_c
bad=$case_dir.tooDense
copy_case "$case_dir" "$bad"
sed -i 's/volScalarFieldValue c 0.553/volScalarFieldValue c 0.59/' "$bad/system/setFieldsDict"
mesh_case "$bad"
if (cd "$bad" && granularTwoPhaseFoam > log.solver 2>&1); then
    echo "a column at c = 0.59 > c_c ran to the end"; exit 1
fi
grep -q "run diverged at t = .*solid fraction outside \[0, c_c)" "$bad/log.solver" \
    || { echo "no divergence message:"; tail -20 "$bad/log.solver"; exit 1; }
echo "c = 0.59 > c_c stopped as diverged: ok"
