#!/usr/bin/env bash
# The Launder-Sharma model of Eqs. (5)-(6) in granularTwoPhaseFoam against
# the analytic decay of homogeneous turbulence in clear water at rest: with
# no production, no gradients (so D = E = 0) and R_t ~ 800 (f_2 = 1),
#   dk/dt = -epsilon, d epsilon/dt = -C_2 epsilon^2 / k
#   => k(t) = k0 (1 + (C_2 - 1) (eps0 / k0) t)^(-1 / (C_2 - 1)).
# Then the same water with grains (c = 0.02, uniform): in the middle of the
# tank, away from the settling fronts, the drag correlation term
# 2 rho_s c (1 - alpha) k / tau_p adds r k to the k and C_e3 r epsilon to the
# epsilon equation, r = 2 rho_s c (1 - alpha) / (tau_p rho_f (1 - c)),
# alpha = 1 / (1 + tau_p / (0.165 k / epsilon)) (Eq. (7)): k(0.5 s) against
# the same ODEs integrated here with the solver's tau_p.
# Usage: turbulence_decay_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"

decay_case() {  # <dir> <c>
    generate_case "$spec" "$1" --set cell_size=0.01 --set time.end=0.5 --set write_interval=0.5 \
        --set turbulence.model=LaunderSharma --set turbulence.k=0.01 --set turbulence.epsilon=0.01
    # no walls for k and epsilon, a uniform field everywhere
    sed -i 's/type fixedValue; value uniform 1e-15;/type zeroGradient;/' "$1/0/k" "$1/0/epsilon"
    sed -i "s/volScalarFieldValue c 0.553/volScalarFieldValue c $2/; s/volScalarFieldValue c 0 /volScalarFieldValue c $2 /" \
        "$1/system/setFieldsDict"
    mesh_case "$1"
    run_solver "$1"
}

spec=$1
work=$2/turbulence
decay_case "$work/clear" 0
k0=0.01; eps0=0.01; C2=1.92; t=0.5
expected=$(awk -v k0=$k0 -v e0=$eps0 -v C2=$C2 -v t=$t 'BEGIN { printf "%.8g", k0 * (1 + (C2 - 1) * e0 / k0 * t) ^ (-1 / (C2 - 1)) }')
middle=165  # row 5, column 15 of the 30 x 10 cells
check "clear water k(0.5 s) [m2/s2]" "$(scalar_value "$work/clear/0.5/k" $middle)" near "$expected:0.01"
grep -q "Selecting fluidTurbulence LaunderSharma" "$work/clear/log.solver"

decay_case "$work/grains" 0.02
tauP=$(scalar_value "$work/grains/0.5/tauP" $middle)
expected=$(awk -v k=$k0 -v e=$eps0 -v C2=$C2 -v t=$t -v tp="$tauP" -v c=0.02 'BEGIN {
    rhoS = 2500; rhoF = 1010; C3 = 1; n = 200000; h = t / n
    for (i = 0; i < n; i++) {
        alpha = 1 / (1 + tp / (0.165 * k / e))
        r = 2 * rhoS * c * (1 - alpha) / (tp * rhoF * (1 - c))
        dk = -e - r * k; de = -C2 * e * e / k - C3 * r * e
        k += h * dk; e += h * de
    }
    printf "%.8g", k }')
check "k(0.5 s) with grains [m2/s2]" "$(scalar_value "$work/grains/0.5/k" $middle)" near "$expected:0.02"
check "grains damp the turbulence" "$(scalar_value "$work/grains/0.5/k" $middle)" lt "$(scalar_value "$work/clear/0.5/k" $middle)"
