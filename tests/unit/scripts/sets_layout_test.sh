#!/usr/bin/env bash
# scripts/validate keeps its default layout (--ranks $(nproc) --jobs 1) only
# when no argument chooses one, on its command line or inside an @FILE.
set -euo pipefail
source "${1:?usage: sets_layout_test.sh SCRIPTS_DIR}/lib.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '# options\n--set settled_contacts.active=1\n' > "$dir/physics.args"
printf '# layout\n--jobs 2 --ranks 1\n' > "$dir/layout.args"
printf '#--engine slurm\n' > "$dir/commented.args"
bad=0
expect() {
    local want=$1 got=no
    shift
    if gc_sets_layout "$@"; then got=yes; fi
    [ "$got" = "$want" ] || { echo "gc_sets_layout $*: $got, expected $want"; bad=1; }
}
expect no --cell-size 0.002
expect yes --cell-size 0.002 --jobs 2
expect yes -j2
expect yes --engine=slurm
expect no "@$dir/physics.args"
expect yes "@$dir/physics.args" "@$dir/layout.args"
expect no "@$dir/commented.args"
[ "$bad" -eq 0 ] && echo "gc_sets_layout: every layout option seen, in @FILE too"
exit "$bad"
