#!/usr/bin/env bash
# CI regression: Case 2 on a coarse 5 mm grid to 0.66 s, checked by
# `collapse validate` against the paper's runout and the digitized
# experiments with stated tolerances, and pinned to the values this solver
# gave when they were recorded, so that a change in the numerics shows.
#
# Stated tolerances: solid mass 1e-5 (the paper's figure); L(c = 0.5) at
# 0.66 s within 10 % of the paper's 11.1 cm (5 mm: -6.9 %; 2 mm: +5.0 %,
# docs/numerics.md). Pins (recorded at 5 mm with the mixture predictor,
# SIMPLEC and 3 outer correctors, Eq. (17) evaluated at the bed's faces and
# the friction of partly filled cells, docs/numerics.md): H 2.842 cm, L
# 10.332 cm within 2 % (nu_max 10 instead of 1: 2.844 and 10.330; without
# the partly filled cells' friction: 2.633 and 11.363; with the wall cell's
# viscosity on the bed: 2.555 and 11.388; 12 correctors
# without the predictor: 2.454 and 11.463; 3 without it: 2.49 and 11.32;
# with upwind c 1.50 and 8.18).
# Usage: regression_test.sh <case2-loose spec> <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
case_dir=$3/regression5mm
generate_case "$1" "$case_dir" --set cell_size=0.005 --set time.end=0.66
mesh_case "$case_dir"
run_solver "$case_dir"

collapse validate "$case_dir" --packing loose --experiments "$2" \
    --tolerance mass=1e-5 --tolerance paper_L=0.10
check "pinned H(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'H(c=0.5)')" near "0.02842:0.02"
check "pinned L(c=0.5) at 0.66 s [m]" "$(diagnostics_column "$case_dir" 'L(c=0.5)')" near "0.10332:0.02"
