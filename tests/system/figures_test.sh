#!/usr/bin/env bash
# The paper's field figures of a coarse Case 2 run: its <case>.foam opens in
# ParaView's reader (pvpython) with the mesh's cell count, and
# `collapse figures` draws PNGs that are not blank, with the experiment's
# surface, also from a parallel run's processor directories; `collapse
# animate` makes an MP4 of one frame per written time; a figure that cannot
# be written stops with its name and leaves nothing half-written; a colour it
# does not know is refused.
# Usage: figures_test.sh <case2-loose spec> <experiments dir> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
work=$3/figures
rm -rf "$work" && mkdir -p "$work"
python=${GC_PYTHON:-/usr/bin/python3}
generate_case "$1" "$work/run" --set cell_size=0.01 --set time.end=0.66 --set write_interval=0.22
collapse run "$work/run" > "$work/run.out" 2>&1 || { cat "$work/run.out"; exit 1; }

cat > "$work/cells.py" <<'PY'
import sys
from paraview import servermanager
from paraview.simple import MergeBlocks, OpenFOAMReader
reader = OpenFOAMReader(FileName=sys.argv[1])
reader.MeshRegions = ["internalMesh"]
merged = MergeBlocks(Input=reader)
merged.UpdatePipeline(max(reader.TimestepValues))
data = servermanager.Fetch(merged)
print(data.GetNumberOfCells(), data.GetCellData().GetArray("c").GetNumberOfTuples())
PY
read -r cells values < <(pvpython "$work/cells.py" "$work/run/case2-loose.foam" 2>/dev/null | tail -1)
check "cells ParaView reads" "$cells" near "300:0"
check "values of c ParaView reads" "$values" near "300:0"

collapse figures "$work/run" --out "$work/figs" --packing loose --experiments "$2" > "$work/figs.out" 2>&1 \
    || { cat "$work/figs.out"; exit 1; }
collapse figures "$work/run" --out "$work/figs" --times 0.44 --color us > "$work/figs-us.out" 2>&1 \
    || { cat "$work/figs-us.out"; exit 1; }
for png in field_p_d_t0.66.png field_us_t0.44.png; do
    [ -s "$work/figs/$png" ] || { echo "missing $png:"; cat "$work/figs.out"; exit 1; }
done
# Not blank: the share of pixels that are not white, and the colours used
read -r inked colours < <("$python" - "$work/figs/field_p_d_t0.66.png" <<'PY'
import sys
import matplotlib.image as image
import numpy as np
rgb = image.imread(sys.argv[1])[:, :, :3]
print(f"{np.mean(np.any(rgb < 0.95, axis=2)):.3f}", len(np.unique((rgb * 255).astype(int).reshape(-1, 3), axis=0)))
PY
)
check "share of the figure inked" "$inked" gt 0.2
check "colours in the figure" "$colours" gt 100
grep -q "field_p_d_t0.66.png" "$work/figs.out" || { cat "$work/figs.out"; exit 1; }
# The animation: one frame per written time (0.22, 0.44, 0.66)
collapse animate "$work/run" --out "$work/run.mp4" > "$work/animate.out" 2>&1 || { cat "$work/animate.out"; exit 1; }
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/run.mp4")
check "frames of the animation" "$frames" near "3:0"
# A parallel run before its times are reconstructed: read from processor*/
generate_case "$1" "$work/ranks" --set cell_size=0.01 --set time.end=0.22 --set write_interval=0.22
collapse run "$work/ranks" --ranks 2 > "$work/ranks.out" 2>&1 || { cat "$work/ranks.out"; exit 1; }
rm -r "$work/ranks/0.22"
[ -d "$work/ranks/processor1/0.22" ] || { echo "no time 0.22 in processor1"; ls "$work/ranks/processor1"; exit 1; }
collapse figures "$work/ranks" --out "$work/figs-ranks" --times 0.22 > "$work/figs-ranks.out" 2>&1 \
    || { cat "$work/figs-ranks.out"; exit 1; }
[ -s "$work/figs-ranks/field_p_d_t0.22.png" ] || { echo "no figure of the decomposed run"; cat "$work/figs-ranks.out"; exit 1; }
# A figure that cannot be written (a folder in its place): one message naming
# it, a failed status, no temporary file left, the figure before it complete
rm -rf "$work/figs-fail" && mkdir -p "$work/figs-fail/field_p_d_t0.44.png"
status=0
collapse figures "$work/run" --out "$work/figs-fail" --times 0.22 0.44 > "$work/fail.out" 2>&1 || status=$?
check "exit status of an unwritable figure" "$status" gt 0
grep -q "field_p_d_t0.44.png: could not write the figure" "$work/fail.out" || { cat "$work/fail.out"; exit 1; }
[ -z "$(find "$work/figs-fail" -name '*.tmp')" ] || { echo "temporary figure left:"; ls -la "$work/figs-fail"; exit 1; }
[ -s "$work/figs-fail/field_p_d_t0.22.png" ] || { echo "the figure before it is gone"; ls -la "$work/figs-fail"; exit 1; }
status=0
collapse figures "$work/run" --out "$work/figs" --color pressure > "$work/bad.out" 2>&1 || status=$?
check "exit status of an unknown colour" "$status" near "3:0"
grep -q "allowed p_d, c, us, slip" "$work/bad.out" || { cat "$work/bad.out"; exit 1; }
echo "field figures: ok"
