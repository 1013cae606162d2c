#!/usr/bin/env bash
# The validation campaign end to end on 1 cm grids (the README's main
# command uses 2 and 5 mm): generate, run, extract, validate, report; then
# the same command again finds everything done and redoes nothing.
# Usage: campaign_test.sh <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
out=$2/campaign
rm -rf "$out"
collapse campaign validate --out "$out" --experiments "$1" --cell-size 0.01 --dense-cell-size 0.01 \
    > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
for f in report/report.html report/report.md validation-case2-loose.txt validation-case3-dense.txt \
         runs/case2-loose/results.h5 runs/case3-dense/results.h5 report/case2-loose_front.png; do
    [ -s "$out/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q "paper_L@0.66" "$out/validation-case2-loose.txt" || { cat "$out/validation-case2-loose.txt"; exit 1; }
for video in case2-loose.mp4 case3-dense.mp4; do
    [ -s "$out/report/$video" ] && grep -q "($video)" "$out/report/report.md" \
        || { echo "animation $video not linked from the report"; exit 1; }
done
# The field figures are in the report, and load from it
for png in fields-case2-loose/field_p_d_t0.66.png fields-case3-dense/field_p_d_t3.png; do
    [ -s "$out/report/$png" ] && grep -q "($png)" "$out/report/report.md" \
        || { echo "field figure $png not in the report"; ls -R "$out/report"; exit 1; }
done
# The HDF5 files as a user reads them: h5py against the schema, then the
# schema page's plotting example run as it is written there.
python=${GC_PYTHON:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)
for name in case2-loose case3-dense; do
    "$python" "$here/hdf5_schema_check.py" "$out/runs/$name/results.h5"
done
example=$2/hdf5-example
rm -rf "$example" && mkdir -p "$example/runs/case2-2mm"
ln -s "$out/runs/case2-loose/results.h5" "$example/runs/case2-2mm/results.h5"
awk '/^```python/ { block = ""; inside = 1; next } /^```/ { inside = 0 } inside { block = block $0 "\n" }
     END { printf "%s", block }' "$here/../../docs/hdf5-schema.md" > "$example/plot.py"
(cd "$example" && MPLBACKEND=Agg "$python" plot.py) || { cat "$example/plot.py"; exit 1; }
[ "$(stat -c %s "$example/runout.png")" -gt 10000 ] || { echo "the schema's example drew no figure"; exit 1; }
size=$(stat -c %s "$out/runs/case2-loose/log.solver")
collapse campaign validate --out "$out" --experiments "$1" --cell-size 0.01 --dense-cell-size 0.01 \
    > "$out.again.log" 2>&1
grep -q "case2-loose: done already" "$out.again.log" && grep -q "case3-dense: done already" "$out.again.log" \
    || { cat "$out.again.log"; exit 1; }
check "solver log of a finished run untouched" "$(stat -c %s "$out/runs/case2-loose/log.solver")" near "$size:0"
# The report written again lists each field figure once, and reads in a browser.
check "field figure of 0.66 s in the rewritten report" "$(grep -c 'field_p_d_t0.66.png' "$out/report/report.html")" near "1:0"
"$here/report_in_browser.sh" "$out/report" "$2"
# Another grid in the same folder would mix runs: refused before anything runs.
if collapse campaign validate --out "$out" --experiments "$1" --cell-size 0.005 > "$out.other.log" 2>&1; then
    echo "a campaign folder made with another grid was reused"; exit 1
fi
grep -q "generated from other parameters" "$out.other.log" || { cat "$out.other.log"; exit 1; }
# Each packing's end time is the campaign's to set (the long-run checks need runs past rest).
short=$2/campaign-short
rm -rf "$short"
collapse campaign validate --out "$short" --experiments "$1" --cell-size 0.01 --dense-cell-size 0.01 \
    --loose-end 0.3 --dense-end 0.4 --set settled_contacts.active=1 --set time.end=9 \
    > "$short.log" 2>&1 || { tail -30 "$short.log"; exit 1; }
for run in case2-loose:0.3 case3-dense:0.4; do
    grep -Eq "^endTime +${run#*:};" "$short/runs/${run%%:*}/system/controlDict" \
        || { grep endTime "$short/runs/${run%%:*}/system/controlDict"; exit 1; }
    # --set reaches both cases, and the campaign's own end times win over it
    grep -Eq "^settled_contacts.active = 1$" "$short/runs/${run%%:*}/case-spec.ini" \
        || { grep settled_contacts "$short/runs/${run%%:*}/case-spec.ini"; exit 1; }
done
# A bad --set names its key and stops before the campaign folder exists.
bad=$2/campaign-bad
rm -rf "$bad"
if collapse campaign validate --out "$bad" --experiments "$1" --set settled_contacts.dilation_strain=-1 \
    > "$bad.log" 2>&1; then
    echo "a negative dilation strain was accepted"; exit 1
fi
grep -q "settled_contacts.dilation_strain = -1 is out of range" "$bad.log" && [ ! -e "$bad" ] \
    || { cat "$bad.log"; ls -la "$bad"; exit 1; }
echo "campaign end to end, resumed, guarded, with its own end times and settings: ok"
