#!/usr/bin/env bash
# SIGTERM at the worst instant of `collapse extract` and `collapse report`:
# GC_FAULT_TERM_AT_WRITE=N sends it at the N-th atomic write, with the new
# file complete under its temporary name and the old one not yet replaced.
# The process dies of the signal; every output is then the complete old
# file (or absent when there was none), never a part of either; a rerun
# finishes, leaves no temporary file, and writes what an uninterrupted run
# writes (byte for byte; the HDF5 file's contents).
# Usage: sigterm_outputs_test.sh <case2-loose spec> <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
work=$3/sigterm
rm -rf "$work" && mkdir -p "$work"
generate_case "$1" "$work/run" --set cell_size=0.01 --set time.end=0.66 --set write_interval=0.22
collapse run "$work/run" > "$work/run.out" 2>&1 || { cat "$work/run.out"; exit 1; }

terminated() {  # terminated LOG command...: the command must die of SIGTERM
    local log=$1 status=0; shift
    GC_FAULT_TERM_AT_WRITE=$at "$@" > "$log" 2>&1 || status=$?
    check "exit status, SIGTERM at write $at of $(basename "$log")" "$status" near "143:0"
}
same_outputs() {  # same_outputs REFERENCE DIR: every complete file as the reference's
    local f
    while IFS= read -r f; do
        cmp -s "$1/$f" "$2/$f" || { echo "$2/$f differs from $1/$f"; exit 1; }
    done < <(cd "$1" && find . -type f ! -name '*.log' ! -name '*.tmp' | sort)
}

same_h5() {  # same_h5 A B: the same groups, datasets, attributes and values
    diff <(h5dump "$1" | tail -n +2) <(h5dump "$2" | tail -n +2) > /dev/null
}

# extract: its one write is the HDF5 file (whose bytes differ from run to
# run: HDF5 stamps its objects; the contents are compared)
collapse extract "$work/run" --out "$work/reference.h5" > /dev/null
at=1 terminated "$work/extract.new.log" collapse extract "$work/run" --out "$work/new.h5"
[ ! -e "$work/new.h5" ] || { echo "a file appeared without its write completing"; exit 1; }
cp "$work/reference.h5" "$work/old.h5"
at=1 terminated "$work/extract.old.log" collapse extract "$work/run" --out "$work/old.h5"
cmp -s "$work/old.h5" "$work/reference.h5" || { echo "the old HDF5 file was changed"; exit 1; }
collapse extract "$work/run" --out "$work/new.h5" > /dev/null
same_h5 "$work/new.h5" "$work/reference.h5" || { echo "the rerun's HDF5 differs from an uninterrupted one"; exit 1; }
[ ! -e "$work/new.h5.tmp" ] || { echo "the rerun left new.h5.tmp"; exit 1; }

# report: its first table, a gnuplot script, a figure, report.md and report.html
report=(collapse report "$work/run" --packing loose --experiments "$2")
"${report[@]}" --out "$work/reference-report" > /dev/null
for at in 1 11 12 22 23; do
    cp -r "$work/reference-report" "$work/report-$at"
    terminated "$work/report-$at.log" "${report[@]}" --out "$work/report-$at"
    same_outputs "$work/reference-report" "$work/report-$at"
done
"${report[@]}" --out "$work/report-23" > /dev/null
same_outputs "$work/reference-report" "$work/report-23"
[ -z "$(find "$work/report-23" -name '*.tmp')" ] || { echo "temporary files left:"; find "$work/report-23" -name '*.tmp'; exit 1; }
echo "SIGTERM during extract and report: nothing torn, reruns complete: ok"
