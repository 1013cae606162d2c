#!/usr/bin/env bash
# A film of grains stops on the bed by Coulomb friction: one row of 2 mm
# cells on the bed of a dry tank (cases/static-pile.ini with pile_slope = 0)
# partly filled with grains (c = 0.3, below c_o: no elastic pressure of its
# own), sliding at 5 cm/s. The bed under the film carries the Coulomb
# stress of its load (docs/numerics.md, "Partly filled cells"): it
# decelerates at eta_1 g = 4.22 m/s^2 (28.9 mm/s left at 5 ms; measured
# 28.6) and stops within 12 ms. Without the film's friction the bed's is
# Eq. (16)'s only and the film slides on (49.6 mm/s at 10 ms, with
# film_friction.active = 0).
# Usage: film_stops_test.sh <static-pile spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
source "$(dirname "$0")/film_case.sh"

spec=$1
case_dir=$2/film
film_case "$case_dir"
# The friction acts on the sliding, across gravity: u_x
check "film's largest u_x at 5 ms [m/s]" "$(max_grain_speed "$case_dir/0.005" 0.2 1)" near "0.0289:0.1"
# Stopped: below 1 % of its start (6e-5 m/s measured; creep at nu_max)
check "film's largest u_x at 20 ms [m/s]" "$(max_grain_speed "$case_dir/0.02" 0.2 1)" lt 5e-4
check "relative solid mass change" "$(solid_mass_change "$case_dir")" lt 1e-9

# The paper's model as written (film_friction.active = 0): no friction below
# c_o, and the film slides on
film_case "$2/film-frictionless" --set film_friction.active=0
check "frictionless film's largest u_x at 10 ms [m/s]" "$(max_grain_speed "$2/film-frictionless/0.01" 0.2 1)" gt 0.045
