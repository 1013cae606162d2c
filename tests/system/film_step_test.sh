#!/usr/bin/env bash
# The film of film_stops_test.sh, which also falls into itself (c = 0.3
# has no contact pressure, so its grains drop towards the bed within its
# cell), at steps of 2.5e-4, 6.25e-5 and 1.5625e-5 s with time.flux_memory
# = 1: the fall's largest u_y at 20 ms converges as the step is refined
# (measured 60.7, 43.0, 40.4 mm/s: increments 17.6 and 2.7 mm/s). With
# v1912's share (flux_memory = 0) it does not: 19.4, 9.3, 3.2 mm/s, the
# surface face forgetting its flux at every step (docs/numerics.md,
# "Convergence in the step"). The stop itself converges under either.
# Usage: film_step_test.sh <static-pile spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
source "$(dirname "$0")/film_case.sh"

spec=$1
fall() {
    film_case "$2/film-step-$1" --set time.flux_memory=1 --set time.max_delta_t="$1"
    max_grain_speed "$2/film-step-$1/0.02" 0.2 2
}
coarse=$(fall 2.5e-4 "$2")
middle=$(fall 6.25e-5 "$2")
fine=$(fall 1.5625e-5 "$2")
echo "largest u_y of the film at 20 ms [m/s]: $coarse, $middle, $fine"
increment() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; print d < 0 ? -d : d }'; }
first=$(increment "$coarse" "$middle")
second=$(increment "$middle" "$fine")
check "second increment / first" "$(awk -v a="$second" -v b="$first" 'BEGIN { print a / b }')" lt 0.33
check "finest two apart, relative" "$(awk -v a="$second" -v b="$fine" 'BEGIN { print a / b }')" lt 0.1
check "relative solid mass change" "$(solid_mass_change "$2/film-step-1.5625e-5")" lt 1e-9
