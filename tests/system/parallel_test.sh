#!/usr/bin/env bash
# Case 2 on a coarse 5 mm grid to 0.2 s, serially and decomposed on 2 MPI
# ranks: H and L of both contours within 1 % of each other (the requirement is
# of the 2 mm run; the coarse grid keeps it inside CI's time), and solid mass
# conserved on 2 ranks. The tank is cut to 12 cm so that the split between
# the ranks (x = 6 cm) is the column's front: the collapse crosses it at once
# (processor faces once took the wall treatment and lost mass there).
# Usage: parallel_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
base=$2/parallel
generate_case "$1" "$base.serial" --set cell_size=0.005 --set time.end=0.2 --set write_interval=0.2 \
    --set tank_length=0.12 --set "probes.bed=0.02 0.05 0.1"
copy_case "$base.serial" "$base.ranks2"
cat > "$base.ranks2/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
DICT

mesh_case "$base.serial"
run_solver "$base.serial"

mesh_case "$base.ranks2"
(cd "$base.ranks2" && decomposePar > log.decomposePar 2>&1) || { cat "$base.ranks2/log.decomposePar"; exit 1; }
(cd "$base.ranks2" && mpirun --allow-run-as-root --oversubscribe -np 2 \
    -x WM_PROJECT_DIR -x LD_LIBRARY_PATH -x PATH granularTwoPhaseFoam -parallel > log.solver 2>&1) \
    || { tail -30 "$base.ranks2/log.solver"; exit 1; }

mass=$(solid_mass_change "$base.ranks2")
check "relative solid mass change on 2 ranks" "$mass" lt 1e-5
check_same_columns 0.01 "on 2 ranks" "$base.ranks2" "$base.serial" 'H(c=0.5)' 'L(c=0.5)' 'H(c=0.1)' 'L(c=0.1)'
