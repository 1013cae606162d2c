#!/usr/bin/env bash
# The pipeline's stages include only the stages below them (tools/CMakeLists.txt).
set -euo pipefail
src=${1:?usage: layering_test.sh TOOLS_SRC_DIR}
order=(common spec casegen run results validation report studies cli commands app)
rank() { local i; for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
for dir in "$src"/*/; do
    stage=$(basename "$dir")
    r=$(rank "$stage")
    [ "$r" -ge 0 ] || { echo "tools/src/$stage: not a stage of the layering"; bad=1; continue; }
    while IFS=: read -r file _ inc; do
        target=$(sed -E 's/.*#include "([^/"]+)\/.*/\1/' <<<"$inc")
        t=$(rank "$target")
        [ "$t" -lt 0 ] && continue   # closures/, diagnostics/: the solver's plain C++ below everything
        if [ "$t" -gt "$r" ]; then echo "${file#"$src"/} includes $target/ (above $stage/)"; bad=1; fi
    done < <(grep -rn '#include "[^/"]*/' "$dir" || true)
done
[ "$bad" -eq 0 ] && echo "layering: every include runs down"
exit "$bad"
