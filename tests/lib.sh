# Helpers for the OpenFOAM case tests (sourced).

# copy_case <source case> <destination>: a fresh copy of a case's files
copy_case() {
    rm -rf "$2" && mkdir -p "$(dirname "$2")" && cp -r "$1" "$2"
}

# generate_case <spec> <case dir> [collapse generate options]: a fresh case from a spec
generate_case() {
    local spec=$1 dir=$2
    shift 2
    rm -rf "$dir" && mkdir -p "$(dirname "$dir")"
    collapse generate "$spec" --out "$dir" "$@" > /dev/null
}

# mesh_case <case>: blockMesh, and setFields when the case has a setFieldsDict
mesh_case() {
    (cd "$1" && blockMesh > log.blockMesh 2>&1) || { cat "$1/log.blockMesh"; return 1; }
    if [ -f "$1/system/setFieldsDict" ]; then
        (cd "$1" && setFields > log.setFields 2>&1) || { cat "$1/log.setFields"; return 1; }
    fi
}

# prepared_column <case3-dense spec> <case dir> [collapse generate options]:
# Case 3's column, meshed, with the dense deposit's long-run settings
# (settled contacts with shear dilation from a lone grain's rest test and
# rest_speed, stiff prepared contacts, the face-zone compression over one
# cell, docs/numerics.md "Stiff prepared contacts")
prepared_column() {
    local spec=$1 dir=$2
    shift 2
    generate_case "$spec" "$dir" --set settled_contacts.active=1 --set settled_contacts.dilation_strain=3 \
        --set settled_contacts.rest_shear_factor=30 --set settled_contacts.rest_speed=1 \
        --set settled_contacts.stiff_onset=1 --set regularisation.packing_compression=10 \
        --set regularisation.packing_compression_cells=1 "$@"
    mesh_case "$dir"
}

# run_solver <case>: granularTwoPhaseFoam, failing with the tail of its log
run_solver() {
    (cd "$1" && granularTwoPhaseFoam > log.solver 2>&1) || { tail -40 "$1/log.solver"; return 1; }
    if grep -q "Could not open library" "$1/log.solver"; then
        grep -A2 "Could not open library" "$1/log.solver"; return 1
    fi
}

# solve_case <spec> <case dir> [collapse generate options]: a fresh case,
# meshed and run
solve_case() {
    generate_case "$@"
    mesh_case "$2"
    run_solver "$2"
}

# vector_component <field file> <cell index> <component 1-3>: one entry of a
# written nonuniform vector internalField
vector_component() {
    awk -v want="$2" -v comp="$3" '
        /^internalField/ { inside = 1; next }
        inside && /^[(]/ && !started { started = 1; next }
        started { if (n++ == want) { gsub(/[()]/, ""); split($0, v, " "); print v[comp]; exit } }
    ' "$1"
}

# scalar_value <field file> <cell index>: one entry of a written scalar
# internalField (uniform or nonuniform)
scalar_value() {
    awk -v want="$2" '
        /^internalField/ { if ($2 == "uniform") { sub(";", "", $3); print $3; exit } inside = 1; next }
        inside && /^[(]/ { started = 1; next }
        started { if (n++ == want) { print $1; exit } }
    ' "$1"
}

# diagnostics_column <case> <column name> [time]: the value of a
# collapseDiagnostics column at the last row, or at the first row at or after
# the given time (a resumed run writes under postProcessing/collapse/<restart
# time>: the latest one counts)
diagnostics_column() {
    local start
    start=$(ls "$1/postProcessing/collapse" | sort -g | tail -1)
    awk -v name="$2" -v at="${3:-}" '
        /^# Time/ { sub(/^# /, ""); n = split($0, h, /\t/); for (i = 1; i <= n; i++) { gsub(/ /, "", h[i]); if (h[i] == name) col = i } }
        !/^#/ && !found { last = $col; if (at != "" && $1 + 1e-9 >= at + 0) found = 1 }
        END { if (!col) { print "no column " name > "/dev/stderr"; exit 1 } print last }
    ' "$1/postProcessing/collapse/$start/collapseDiagnostics.dat"
}

# latest_time <case>: the name of the case's latest time directory
latest_time() {
    (cd "$1" && ls -d [0-9]* | sort -g | tail -1)
}

# solid_mass_change <case>: |relative solid mass change| the solver logged last
solid_mass_change() {
    distance "$(grep "Solid mass relative change" "$1/log.solver" | tail -1 | awk '{print $NF}')"
}

# distance <a> [b]: |a - b| (b defaults to 0)
distance() {
    awk -v a="$1" -v b="${2:-0}" 'BEGIN { d = a - b; print (d < 0 ? -d : d) }'
}

# check <name> <value> <op> <bound>: op is lt, gt, or near with bound "<expected>:<relative tolerance>"
check() {
    awk -v name="$1" -v v="$2" -v op="$3" -v b="$4" 'BEGIN {
        ok = 0
        if (op == "lt") ok = (v + 0 < b + 0)
        else if (op == "gt") ok = (v + 0 > b + 0)
        else if (op == "near") { split(b, e, ":"); d = v - e[1]; if (d < 0) d = -d; t = e[2] * (e[1] < 0 ? -e[1] : e[1]); ok = (d <= t) }
        printf "%-40s %s %s %s: %s\n", name, v, op, b, ok ? "ok" : "FAILED"
        exit !ok
    }'
}

# Largest "deltaT = x" the solver chose, largest c after any solid mass
# solve, and largest Courant number it printed, over the whole log of case $1
max_delta_t() {
    awk '/^deltaT = /{ if ($3 > m) m = $3 } END { printf "%.10g\n", m }' "$1/log.solver"
}
max_solid_fraction() {
    awk '/^Solid fraction: min/{ if ($NF > m) m = $NF } END { printf "%.10g\n", m }' "$1/log.solver"
}
max_courant() {
    awk '/^Courant Number max:/{ if ($4 > m) m = $4 } END { printf "%.10g\n", m }' "$1/log.solver"
}

# Largest distance of a diagnostics time of case $1 from a multiple of $2
diagnostics_time_offset() {
    awk -v dt="$2" '!/^#/ { k = $1 / dt; r = k - int(k + 0.5); if (r < 0) r = -r; if (r * dt > m) m = r * dt }
        END { printf "%.3g\n", m + 0 }' "$1"/postProcessing/collapse/*/collapseDiagnostics.dat
}

# Largest magnitude of a written vector internalField (e.g. 0.2/Us)
max_vector_magnitude() {
    awk '/^internalField/ { inside = 1; next }
        inside && /^[(]/ { gsub(/[()]/, ""); m2 = $1 * $1 + $2 * $2 + $3 * $3; if (m2 > m) m = m2 }
        inside && /^[)]/ { exit }
        END { printf "%.6g\n", sqrt(m) }' "$1"
}

# Largest grain speed in time directory $1 among the cells with c above $2
# (the cells beside a deposit hold no grains, and their Us is the fluid's);
# with $3 (1-3), of that velocity component only
max_grain_speed() {
    awk -v level="$2" -v component="${3:-0}" '
        FNR == 1 { file++ }
        /^internalField/ { inside = 1; n = 0; started = 0; next }
        inside && !started && /^[(]/ { started = 1; next }
        inside && started && /^[)]/ { inside = 0; next }
        inside && started {
            if (file == 1) c[n] = $1
            else {
                gsub(/[()]/, "")
                m2 = component ? $component * $component : $1 * $1 + $2 * $2 + $3 * $3
                if (c[n] > level && m2 > m) m = m2
            }
            n++
        }
        END { printf "%.6g\n", sqrt(m) }' "$1/c" "$1/Us"
}

# A refinement study's page has an estimate row for L (c = 0.5), and the
# same campaign command again redoes nothing and writes the same page.
# Usage: check_study_page_and_rerun PAGE "RUN NAMES" collapse-args...
check_study_page_and_rerun() {
    local page=$1 runs=$2; shift 2
    grep -Eq '^\| L \(c = 0.5\) \[cm\] \| (monotone|oscillatory|diverging|unchanged) \|' "$page" \
        || { cat "$page"; return 1; }
    cp "$page" "$page.first"
    collapse "$@" > "$page.again.log" 2>&1
    local run
    for run in $runs; do
        grep -q "$run: done already" "$page.again.log" || { cat "$page.again.log"; return 1; }
    done
    cmp -s "$page" "$page.first" || { diff "$page.first" "$page"; return 1; }
}

# A case stopped on 2 ranks at 0.2 s before its times were gathered is
# resumed serially to 0.4 s and then on 2 ranks to 0.6 s: each start must
# begin after the latest time, and H and L end as the uninterrupted run's.
# Usage: check_rank_switch_resume CASE WHOLE collapse-run-args...
check_rank_switch_resume() {
    local dir=$1 whole=$2; shift 2
    first_time() {  # the first time step of the solver's last start
        awk '/Starting time loop/ { n++; t = ""; next } t == "" && /^Time = / { t = $3; last[n] = t }
             END { print last[n] }' "$dir/log.solver"
    }
    [ ! -e "$dir/0.2" ] || { echo "0.2 was gathered before the serial resume"; return 1; }
    sed -i 's/^endTime .*/endTime         0.4;/' "$dir/system/controlDict"
    collapse run "$dir" "$@" --retry-failed > "$dir.serial.out" 2>&1 || { cat "$dir.serial.out"; return 1; }
    check "first time of the serial resume [s]" "$(first_time)" gt 0.2
    rm "$dir/run-state"   # done at 0.4 s: run on to 0.6 s
    sed -i 's/^endTime .*/endTime         0.6;/' "$dir/system/controlDict"
    collapse run "$dir" "$@" --ranks 2 > "$dir.ranks2.out" 2>&1 || { cat "$dir.ranks2.out"; return 1; }
    check "first time of the 2-rank resume [s]" "$(first_time)" gt 0.4
    check_same_columns 0.01 "serial-parallel-serial" "$dir" "$whole" 'H(c=0.5)' 'L(c=0.5)'
}

# check_same_columns <relative tolerance> <what> <case> <reference case> <column>...:
# each collapseDiagnostics column at the case's last row near the reference's
check_same_columns() {
    local tolerance=$1 what=$2 run=$3 reference=$4 column
    shift 4
    for column in "$@"; do
        check "$column $what [m]" "$(diagnostics_column "$run" "$column")" \
            near "$(diagnostics_column "$reference" "$column"):$tolerance"
    done
}
