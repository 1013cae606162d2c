#!/usr/bin/env bash
# collapse remap: Case 2 on a coarse 5 mm grid run to 0.05 s, its state
# mapped onto 4 mm and run on to 0.1 s with collapse run. The mapped case
# starts from the run's grains (cell volume weights: their volume kept to
# 1e-7, the fields' written digits), resumes at 0.05 s and ends with H and
# L within 3 % of the 5 mm run's. A time the run did not write, another
# tank, or a directory already run, is refused with the times or the tank
# named and nothing written.
# Usage: remap_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
base=$2/remap
rm -rf "$base.src" "$base.4mm" "$base.none"
generate_case "$1" "$base.src" --set cell_size=0.005 --set time.end=0.1 --set write_interval=0.05 \
    --set tank_length=0.12 --set "probes.bed=0.02 0.05 0.1"
collapse run "$base.src" > "$base.src.log" 2>&1 || { cat "$base.src.log"; exit 1; }

collapse remap "$base.src" --time 0.05 --out "$base.4mm" --set cell_size=0.004 > "$base.remap.log" 2>&1 \
    || { cat "$base.remap.log" "$base.4mm/log.remap"; exit 1; }
grep -q "with the fields of .* at t = 0.05" "$base.remap.log"

# The grains' volume: sum of c over the cells times the cell area
grains() {
    awk -v area="$2" '/^internalField/ { inside = 1; next } inside && /^[(]/ { started = 1; next }
        started && /^[)]/ { exit } started { s += $1 } END { printf "%.12g\n", s * area }' "$1"
}
src=$(grains "$base.src/0.05/c" 2.5e-5)
check "grains' volume mapped onto 4 mm [m2]" "$(grains "$base.4mm/0.05/c" 1.6e-5)" near "$src:1e-7"

collapse run "$base.4mm" > "$base.4mm.log" 2>&1 || { cat "$base.4mm.log"; exit 1; }
ls "$base.4mm/postProcessing/collapse" | grep -qx "0.05" || { echo "the mapped run did not start at 0.05 s"; exit 1; }
check_same_columns 0.03 "at 0.1 s on 4 mm from the 5 mm state" "$base.4mm" "$base.src" 'H(c=0.5)' 'L(c=0.5)'

status=0
collapse remap "$base.src" --time 0.07 --out "$base.none" > "$base.none.log" 2>&1 || status=$?
check "exit status of a time not written" "$status" near "3:0"
grep -q "no written time t = 0.07; it has: 0.05, 0.1" "$base.none.log" || { cat "$base.none.log"; exit 1; }
[ ! -e "$base.none" ] || { echo "a refused remap left $base.none behind"; exit 1; }
status=0
collapse remap "$base.src" --time 0.05 --out "$base.none" --set tank_height=0.12 > "$base.tank.log" 2>&1 || status=$?
check "exit status of another tank" "$status" near "3:0"
grep -q "allowed only the run's 0.12, 0.1 m" "$base.tank.log" || { cat "$base.tank.log"; exit 1; }
[ ! -e "$base.none" ] || { echo "a refused remap left $base.none behind"; exit 1; }
status=0
collapse remap "$base.src" --time 0.05 --out "$base.4mm" --set cell_size=0.004 > "$base.again.log" 2>&1 || status=$?
check "exit status of a directory already run" "$status" near "3:0"
grep -q "already holds written times" "$base.again.log" || { cat "$base.again.log"; exit 1; }
