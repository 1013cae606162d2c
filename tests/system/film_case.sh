# Sourced by the film tests: film_case DIR [--set key=value]... writes and
# runs, in DIR, one row of 2 mm cells on the bed of a dry tank ($spec: the
# static-pile spec with pile_slope = 0) partly filled with grains (c =
# 0.3, below c_o) sliding at 5 cm/s, for 20 ms.
film_case() {
    local case_dir=$1
    shift
    generate_case "$spec" "$case_dir" --set pile_slope=0 --set tank_length=0.1 \
        --set tank_height=0.04 --set column_width=0.098 --set column_height=0.002 \
        --set "probes.bed=0.02 0.05" --set time.end=0.02 --set write_interval=0.005 "$@"

    # 50 x 20 cells, x fastest: the film is row 0 over the layer's 49 columns
    local nx=50 film_row=0 film_columns=49
    local in_film='k >= row * nx && k < row * nx + columns'
    awk -v nx=$nx -v row=$film_row -v columns=$film_columns '
        /^internalField/ { inside = 1 }
        inside && /^[(]/ { started = 1; k = 0; print; next }
        inside && started && /^[)]/ { inside = 0 }
        inside && started { if ('"$in_film"') $0 = "0.3"; k++ }
        { print }' "$case_dir/0/c" > "$case_dir/0/c.film"
    mv "$case_dir/0/c.film" "$case_dir/0/c"
    awk -v nx=$nx -v rows=20 -v row=$film_row -v columns=$film_columns '
        /^internalField/ {
            print "internalField nonuniform List<vector>"; print nx * rows; print "("
            for (k = 0; k < nx * rows; k++) print ('"$in_film"') ? "(0.05 0 0)" : "(0 0 0)"
            print ");"; next
        }
        { print }' "$case_dir/0/Us" > "$case_dir/0/Us.film"
    mv "$case_dir/0/Us.film" "$case_dir/0/Us"
    mesh_case "$case_dir"
    run_solver "$case_dir"
}

