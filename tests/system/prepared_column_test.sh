#!/usr/bin/env bash
# The prepared column's options (docs/physics.md): Case 3's column on 2 mm
# for its first 0.5 s with stiff prepared contacts, isotropic, with Jaky's
# K_0 = 0.6 (settled_contacts.rest_lateral_ratio) and with Pailha and
# Pouliquen's peak friction K_p = 4 (settled_contacts.peak_friction), and
# with K_p = 8 lost over a strain of its own, 0.05
# (settled_contacts.peak_strain).
# The K_0 column starts from K_0 and keeps it where it is not sheared (its
# bed under the wall), while the face, where it fails, relaxes towards
# isotropic; pushing sideways with 0.6 of its pressure, it holds its face
# better than the isotropic one, and so does the stronger peaked column;
# solid mass is conserved; a restart reads the ratio back instead of
# starting the column from K_0 again. The softened column keeps all of
# its peak where it is not sheared and loses it behind the face, and reads
# what it kept back on a restart.
# Usage: prepared_column_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"

# restart_column <case>: on from its latest time for 0.02 s
restart_column() {
    sed -i 's/^startFrom .*/startFrom latestTime;/; s/^endTime .*/endTime 0.52;/; s/^writeInterval .*/writeInterval 0.02;/' \
        "$1/system/controlDict"
    (cd "$1" && granularTwoPhaseFoam > log.restart 2>&1) || { tail -40 "$1/log.restart"; exit 1; }
}

# On uniform cells, 150 x 50, which the cell indices below count in
run_column() {
    local spec=$1 dir=$2
    shift 2
    prepared_column "$spec" "$dir" --set time.end=0.5 --set write_interval=0.5 --set mesh.coarse_cell_size=0 "$@"
    run_solver "$dir"
}
isotropic=$2/prepared-isotropic
geostatic=$2/prepared-k0
peaked=$2/prepared-peak
softened=$2/prepared-peak-strain
run_column "$1" "$isotropic"
run_column "$1" "$geostatic" --set settled_contacts.rest_lateral_ratio=0.6
run_column "$1" "$peaked" --set settled_contacts.peak_friction=4
run_column "$1" "$softened" --set settled_contacts.peak_friction=8 --set settled_contacts.peak_strain=0.05

check "relative solid mass change" "$(solid_mass_change "$geostatic")" lt 1e-5
check "no lateral ratio written when isotropic" "$(ls "$isotropic/0.5" | grep -c lateralRatio || true)" lt 1
check "no peak share written without a peak strain" "$(ls "$peaked/0.5" | grep -c peakShare || true)" lt 1
# 150 x 50 cells: the bed cell at x = 1 cm, and the cell at x = 5.7 cm,
# y = 2.1 cm behind the face, sheared by about 0.015 by 0.5 s (K 0.605)
ratio="$geostatic/0.5/lateralRatio"
check "K at the bed under the column, unsheared [-]" "$(scalar_value "$ratio" 5)" near "0.6:0.001"
check "K behind the face, sheared [-]" "$(scalar_value "$ratio" 1528)" gt 0.603
check "K beyond the column [-]" "$(scalar_value "$ratio" 40)" gt 0.99999
check "L(c=0.1) at 0.5 s [m], the face held" "$(diagnostics_column "$geostatic" 'L(c=0.1)')" lt \
    "$(diagnostics_column "$isotropic" 'L(c=0.1)')"

# Restarted from 0.5 s for 0.02 s: the sheared cell goes on from its ratio
restart_column "$geostatic"
check "K behind the face after the restart [-]" "$(scalar_value "$geostatic/0.52/lateralRatio" 1528)" gt \
    "$(scalar_value "$ratio" 1528)"

# The peak friction: 4 (c* - c_o) on eta(I) where the column keeps its
# prepared onset, lost where the face dilates
grep -q "peak_friction 4" "$peaked/log.solver" || { echo "FAIL: the solver did not read peak_friction 4"; exit 1; }
check "relative solid mass change, peaked" "$(solid_mass_change "$peaked")" lt 1e-5
check "L(c=0.1) at 0.5 s [m], the peaked face held" "$(diagnostics_column "$peaked" 'L(c=0.1)')" lt \
    "$(diagnostics_column "$isotropic" 'L(c=0.1)')"

# The softened peak: all of it kept at the bed under the column, lost
# behind the face over its strain; a restart goes on from what was kept
grep -q "peak_strain 0.05" "$softened/log.solver" || { echo "FAIL: the solver did not read peak_strain 0.05"; exit 1; }
share="$softened/0.5/peakShare"
check "peak share at the bed under the column, unsheared [-]" "$(scalar_value "$share" 5)" gt 0.99
check "peak share behind the face, sheared [-]" "$(scalar_value "$share" 1528)" lt 0.9
check "relative solid mass change, softened" "$(solid_mass_change "$softened")" lt 1e-5
check "L(c=0.1) at 0.5 s [m], the softened face held" "$(diagnostics_column "$softened" 'L(c=0.1)')" lt \
    "$(diagnostics_column "$isotropic" 'L(c=0.1)')"
restart_column "$softened"
check "peak share behind the face after the restart [-]" "$(scalar_value "$softened/0.52/peakShare" 1528)" lt \
    "$(scalar_value "$share" 1528)"
