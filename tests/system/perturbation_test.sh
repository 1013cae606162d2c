#!/usr/bin/env bash
# The default iteration damps round-off: Case 2 on the 2 mm grid to 0.2 s
# with the pore-pressure solves' tolerance at 1e-8 and at 1e-9 gives the
# same H and both fronts to 0.05 % (measured: to four figures, and at 0.66
# s too). A step or grid study reads its levels' differences as the
# discretisation's only while this holds: the face residual's one-corrector
# iteration at omega 0.5 takes the same perturbation to 0.36 % in L at 0.2
# s and 0.9 % at 0.66 s (docs/numerics.md, "The predictor's residual").
# Usage: perturbation_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
for tolerance in 1e-8 1e-9; do
    solve_case "$1" "$2/perturbed$tolerance" --set time.end=0.2 --set write_interval=0.2 \
        --set time.pressure_tolerance=$tolerance
done
grep -q "tolerance 1e-09; relTol 0.01;" "$2/perturbed1e-9/system/fvSolution" \
    || { grep p_rgh "$2/perturbed1e-9/system/fvSolution"; exit 1; }
check_same_columns 0.0005 "at 0.2 s, pressure tolerance 1e-9 against 1e-8" \
    "$2/perturbed1e-9" "$2/perturbed1e-8" 'H(c=0.5)' 'L(c=0.5)' 'L(c=0.1)'
