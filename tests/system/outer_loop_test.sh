#!/usr/bin/env bash
# The outer loop converges: Case 2 on the 2 mm grid to 0.2 s with the
# spec's 3 outer correctors and with 9 gives the same H and L of the c = 0.5
# contour to 0.5 %. Without the mixture predictor (the scheme before it) the
# same pair differed by several per cent (L 6.6 against 7.1 cm at 12 and 48
# correctors), and more on finer grids (docs/numerics.md). On this grid the
# Courant limit binds: no step may take the Courant number past maxCo = 0.1
# by more than the velocities grow within one step (OpenFOAM's landing on
# output times had taken it to 0.12).
# Usage: outer_loop_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
for n in 3 9; do
    solve_case "$1" "$2/outer$n" --set time.end=0.2 --set write_interval=0.2 --set time.outer_correctors=$n
done
check_same_columns 0.005 "at 0.2 s, 9 against 3 outer correctors" "$2/outer9" "$2/outer3" 'H(c=0.5)' 'L(c=0.5)'
check "largest Courant number, 3 correctors [-]" "$(max_courant "$2/outer3")" lt 0.102
