#!/usr/bin/env bash
# With the face system's residual the mixture predictor converges a step's
# iteration: Case 2 on the 2 mm grid to 0.2 s with 1 and with 3 pressure
# correctors gives the same H and L of the c = 0.5 contour to 0.5 %. With
# the cells' residual (the default) the same pair differs by 2.8 % in L
# (7.31 against 7.11 cm), each corrector moving the answer
# (docs/numerics.md, "The predictor's residual").
# Usage: predictor_residual_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
for n in 1 3; do
    solve_case "$1" "$2/faceResidual$n" --set time.end=0.2 --set write_interval=0.2 \
        --set time.predictor_face_residual=1 --set time.pressure_correctors=$n
done
check_same_columns 0.005 "at 0.2 s, 3 against 1 pressure corrector, face residual" \
    "$2/faceResidual3" "$2/faceResidual1" 'H(c=0.5)' 'L(c=0.5)'
