#!/usr/bin/env bash
# Geostatic stress of a prepared packing (settled_contacts.rest_lateral_ratio,
# docs/physics.md): Case 3's column on 2 mm for its first 0.5 s with stiff
# prepared contacts, isotropic and with Jaky's K_0 = 0.6. The prepared
# column starts from K_0 and keeps it where it is not sheared (its bed under
# the wall), while the face, where it fails, relaxes towards isotropic;
# pushing sideways with 0.6 of its pressure, the column holds its face
# better than the isotropic one; solid mass is conserved; a restart reads
# the ratio back instead of starting the column from K_0 again.
# Usage: geostatic_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"

run_column() {
    generate_case "$1" "$2" --set time.end=0.5 --set write_interval=0.5 \
        --set settled_contacts.active=1 --set settled_contacts.dilation_strain=3 \
        --set settled_contacts.rest_shear_factor=30 --set settled_contacts.rest_speed=1 \
        --set settled_contacts.stiff_onset=1 --set regularisation.packing_compression=10 \
        --set regularisation.packing_compression_cells=1 --set settled_contacts.rest_lateral_ratio="$3"
    mesh_case "$2"
    run_solver "$2"
}
isotropic=$2/geostatic-isotropic
geostatic=$2/geostatic-k0
run_column "$1" "$isotropic" 1
run_column "$1" "$geostatic" 0.6

check "relative solid mass change" "$(solid_mass_change "$geostatic")" lt 1e-5
check "no lateral ratio written when isotropic" "$(ls "$isotropic/0.5" | grep -c lateralRatio || true)" lt 1
# 150 x 50 cells: the bed cell at x = 1 cm, and the cell at x = 5.7 cm,
# y = 2.1 cm behind the face, sheared by about 0.015 by 0.5 s (K 0.605)
ratio="$geostatic/0.5/lateralRatio"
check "K at the bed under the column, unsheared [-]" "$(scalar_value "$ratio" 5)" near "0.6:0.001"
check "K behind the face, sheared [-]" "$(scalar_value "$ratio" 1528)" gt 0.603
check "K beyond the column [-]" "$(scalar_value "$ratio" 40)" gt 0.99999
check "L(c=0.1) at 0.5 s [m], the face held" "$(diagnostics_column "$geostatic" 'L(c=0.1)')" lt \
    "$(diagnostics_column "$isotropic" 'L(c=0.1)')"

# Restarted from 0.5 s for 0.02 s: the sheared cell goes on from its ratio
sed -i 's/^startFrom .*/startFrom latestTime;/; s/^endTime .*/endTime 0.52;/; s/^writeInterval .*/writeInterval 0.02;/' \
    "$geostatic/system/controlDict"
(cd "$geostatic" && granularTwoPhaseFoam > log.restart 2>&1) || { tail -40 "$geostatic/log.restart"; exit 1; }
check "K behind the face after the restart [-]" "$(scalar_value "$geostatic/0.52/lateralRatio" 1528)" gt \
    "$(scalar_value "$ratio" 1528)"
