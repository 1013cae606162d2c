#!/usr/bin/env bash
# The graded mesh (mesh.fine_length, fine_height, coarse_cell_size): Case 3's
# prepared column on 2 mm cells over x < 18 cm and y < 6 cm, growing to 4 mm
# beyond. blockMesh places the cells where the generator wrote the
# cell-by-cell fields (the prepared onsets: above c_o exactly in the column's
# cells), and the run to 0.1 s, on fewer cells, keeps the solid's volume and
# the uniform 2 mm run's H and L.
# Usage: graded_mesh_test.sh <case3-dense spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
base=$2/graded
short=(--set time.end=0.1 --set cell_size=0.002)
grading=(--set mesh.fine_length=0.18 --set mesh.fine_height=0.06 --set mesh.coarse_cell_size=0.004)
prepared_column "$1" "$base.graded" "${short[@]}" "${grading[@]}"
prepared_column "$1" "$base.uniform" "${short[@]}"

# internal_list <field file>: a nonuniform internalField's entries, one a line
internal_list() {
    awk '/^internalField/ { inside = 1; next } inside && /^[(]/ && !started { started = 1; next }
        started && /^[)]/ { exit } started { gsub(/[()]/, ""); print }' "$1"
}
(cd "$base.graded" && postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1) \
    || { cat "$base.graded/log.cellCentres"; exit 1; }
# centre <cell> <component>: a cell centre of blockMesh's mesh
centre() { vector_component "$base.graded/0/C" "$1" "$2"; }
check "cells of the graded mesh (122 x 42)" "$(internal_list "$base.graded/0/C" | wc -l)" near "5124:0"
# x: 90 cells of 2 mm, then 7 growing from 2.2 mm (1.1^7 < 2 > 1.1^8), then
# 25 of 99.13 / 25 mm; y: 30 of 2 mm, 7 growing, 5 of 19.13 / 5 mm
check "x of the last 2 mm cell [m]" "$(centre 89 1)" near "0.179:1e-9"
check "x of the first growing cell [m]" "$(centre 90 1)" near "0.1811:1e-9"
check "x of the cell at the far wall [m]" "$(centre 121 1)" near "0.29801744:1e-8"
check "y of the first growing cell [m]" "$(centre $((30 * 122)) 2)" near "0.0611:1e-9"
check "y of the cell under the lid [m]" "$(centre $((41 * 122)) 2)" near "0.098087178:1e-8"
# Cells whose blockMesh centre is inside the 6 x 4.2 cm column against cells
# the generator gave a prepared onset (above c_o = 0.55)
misplaced=$(paste <(internal_list "$base.graded/0/C") <(internal_list "$base.graded/0/cContactOnset") |
    awk '{ inside = ($1 < 0.06 && $2 < 0.042); prepared = ($4 > 0.55); if (inside != prepared) n++ }
         END { print n + 0 }')
check "cells whose prepared onset is not where blockMesh put the column" "$misplaced" near "0:0"

run_solver "$base.graded"
run_solver "$base.uniform"
check "relative solid mass change on the graded mesh" "$(solid_mass_change "$base.graded")" lt 1e-9
for column in 'H(c=0.5)' 'L(c=0.5)' 'L(c=0.1)' c_max; do
    uniform=$(diagnostics_column "$base.uniform" "$column")
    check "$column at 0.1 s, graded against uniform" "$(diagnostics_column "$base.graded" "$column")" \
        near "$uniform:1e-4"
done
