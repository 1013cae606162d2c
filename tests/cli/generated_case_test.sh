#!/usr/bin/env bash
# Every dictionary `collapse generate` writes for the three Table 2 specs
# parses with OpenFOAM's foamDictionary, the case has the <name>.foam marker
# that ParaView's reader opens, and blockMesh + setFields make the
# mesh and column the spec asks for (5 mm: 60 x 20 cells; Case 2's column
# on the cells whose centres lie inside it).
# Usage: generated_case_test.sh <cases dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
for spec in "$1"/case1-dry.ini "$1"/case2-loose.ini "$1"/case3-dense.ini; do
    dir=$2/generated/$(basename "$spec" .ini)
    generate_case "$spec" "$dir" --set cell_size=0.005
    for dict in "$dir"/system/* "$dir"/constant/* "$dir"/0/*; do
        foamDictionary -keywords "$dict" > /dev/null 2>"$dir/foamDictionary.err" \
            || { echo "foamDictionary cannot parse $dict:"; cat "$dir/foamDictionary.err"; exit 1; }
    done
    # ParaView opens the case by its <name>.foam marker
    name=$(awk -F' *= *' '$1 == "case.name" { print $2 }' "$dir/case-spec.ini")
    [ -f "$dir/$name.foam" ] || { echo "no $name.foam in $dir for ParaView:"; ls "$dir"; exit 1; }
    mesh_case "$dir"
    cells=$(grep -o 'nCells:[0-9]*' "$dir/constant/polyMesh/owner" | cut -d: -f2)
    check "$(basename "$spec") cells" "$cells" near "1200:0"
done
# Case 2's column on the 5 mm grid: 12 x 10 cells (centres at 0.25-5.75 cm
# across, 0.25-4.75 cm up, inside 6 x 4.8 cm) at 0.553
filled=$(awk '/^internalField/{inside=1; next} inside && $1 ~ /^0\.553$/ {n++} END{print n+0}' \
    "$2/generated/case2-loose/0/c")
check "case2-loose column cells" "$filled" near "120:0"
