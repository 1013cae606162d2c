#!/usr/bin/env bash
# Runs collapseDiagnostics through OpenFOAM's postProcess on the tank case
# (serial, or decomposed on N ranks) and compares the row it writes with
# values computed by hand for that case:
#   1 cm cells, column 6 cm x 5 cm at c = 0.553, p = 0, g = (0 -9.81 0).
# Usage: diagnostics_test.sh <prepared case dir> <ranks>
set -euo pipefail
case_dir=$1
ranks=$2
cd "$case_dir"
rm -rf postProcessing processor*

if [ "$ranks" -gt 1 ]; then
    decomposePar -force > log.decomposePar 2>&1 || { cat log.decomposePar; exit 1; }
    mpirun --allow-run-as-root --oversubscribe -np "$ranks" \
        postProcess -parallel -fields '(c p)' > log.postProcess 2>&1 || { tail -30 log.postProcess; exit 1; }
else
    postProcess -fields '(c p)' > log.postProcess 2>&1 || { tail -30 log.postProcess; exit 1; }
fi
if grep -q "Could not open library" log.postProcess; then
    grep -A2 "Could not open library" log.postProcess; exit 1
fi

row=$(grep -v '^#' postProcessing/collapse/0/collapseDiagnostics.dat | tail -1)
# Expected, by hand:
#  H(0.5) = 4.5 + 1 * 0.053 / 0.553 cm     (between the cell centres at 4.5 and 5.5 cm)
#  L(0.5) = 5.5 + 1 * 0.053 / 0.553 cm
#  H(0.1) = 4.5 + 1 * 0.453 / 0.553 cm,  L(0.1) = 5.5 + 1 * 0.453 / 0.553 cm
#  c_max = 0.553
#  pd = -rho_f g.x = 1010 * 9.81 * y: max at y = 9.5 cm, min and bed probes at y = 0.5 cm
#  solid mass = 2500 * 0.553 * (0.06 * 0.05 * 0.01) kg
#  solid beyond x = 4.5 cm: half of the 4-5 cm cell column and all of the
#  5-6 cm one, 1.5 of the 6 filled columns = 0.25
expected="0 0.0459584087 0.0559584087 0.0531916817 0.0631916817 0.553 941.26950 49.54050 49.54050 49.54050 0.041475 0.25"
names="time H0.5 L0.5 H0.1 L0.1 c_max pd_max pd_min pd_bed(0.02) pd_bed(0.25) solid_mass solid_beyond(0.045)"
echo "measured: $row"
echo "expected: $expected"
awk -v got="$row" -v want="$expected" -v names="$names" 'BEGIN {
    n = split(got, g); m = split(want, w); split(names, label)
    if (n != m) { printf "expected %d columns, got %d\n", m, n; exit 1 }
    bad = 0
    for (i = 1; i <= n; i++) {
        tol = 1e-6 * (w[i] < 0 ? -w[i] : w[i]) + 1e-12
        d = g[i] - w[i]; if (d < 0) d = -d
        if (d > tol) { printf "%s: got %s, expected %s\n", label[i], g[i], w[i]; bad = 1 }
    }
    exit bad
}'
