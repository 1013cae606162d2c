#!/usr/bin/env bash
# A report as a person sees it: report.html opened by headless Chromium from
# a copy of its folder (the original set aside, so nothing outside the copy
# can be what loads), every image decoded, every table there, every link
# to a file in the folder, and a screenshot that shows a page.
# Usage: report_in_browser.sh <report dir> <work dir>
set -euo pipefail
report=$(cd "$1" && pwd)
work=$2/report-in-browser
rm -rf "$work" && mkdir -p "$work"
cp -r "$report" "$work/report"
hidden="$report.hidden-by-browser-test"
mv "$report" "$hidden"
trap 'mv "$hidden" "$report"' EXIT

browser() {
    timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars \
        --allow-file-access-from-files "$@" 2>> "$work/chromium.log"
}

# The page is read from inside a frame: its images' decoded sizes and its
# tables, as the browser built them.
cat > "$work/harness.html" <<'EOF'
<!doctype html><html><body>
<iframe id="page" src="report/report.html" width="1280" height="2000"></iframe>
<pre id="result">report not loaded</pre>
<script>
document.getElementById('page').onload = function () {
  var d = this.contentDocument, broken = [];
  for (var i = 0; i < d.images.length; i++) {
    var im = d.images[i];
    if (!im.complete || im.naturalWidth === 0) broken.push(im.getAttribute('src'));
  }
  document.getElementById('result').textContent = 'images=' + d.images.length +
    ' broken=' + broken.length + ' [' + broken.join(' ') + '] tables=' + d.querySelectorAll('table').length;
};
</script></body></html>
EOF
result=$(browser --virtual-time-budget=10000 --dump-dom "file://$work/harness.html" \
    | sed -n 's:.*<pre id="result">\(.*\)</pre>.*:\1:p')
html="$work/report/report.html"
images=$(grep -o '<img ' "$html" | wc -l)
tables=$(grep -o '<table' "$html" | wc -l)
expected="images=$images broken=0 [] tables=$tables"
[ "$images" -gt 0 ] && [ "$tables" -gt 0 ] || { echo "report.html has $images images and $tables tables"; exit 1; }
[ "$result" = "$expected" ] || { echo "Chromium read '$result', expected '$expected'"; tail -5 "$work/chromium.log"; exit 1; }

# Links (the animations) point into the folder.
for href in $(grep -o 'href="[^"]*"' "$html" | sed 's/href="\(.*\)"/\1/'); do
    case "$href" in http*|/*) echo "link $href leaves the report's folder"; exit 1 ;; esac
    [ -s "$work/report/$href" ] || { echo "link $href: no such file in the report's folder"; exit 1; }
done

browser --window-size=1280,4000 --screenshot="$work/screenshot.png" "file://$html" > /dev/null
"${GC_PYTHON:-/usr/bin/python3}" - "$work/screenshot.png" <<'EOF'
import sys
import matplotlib.image as image
pixels = image.imread(sys.argv[1])[:, :, :3]
height, width = pixels.shape[:2]
# Rows with something drawn, and rows with colour (the figures' curves;
# text and table borders are grey).
inked = (pixels.min(axis=2) < 0.9).any(axis=1).mean()
coloured = ((pixels.max(axis=2) - pixels.min(axis=2)) > 0.2).any(axis=1).mean()
assert (width, height) == (1280, 4000), f"screenshot {width} x {height}"
assert inked > 0.5, f"screenshot nearly blank: {inked:.0%} of its rows drawn on"
assert coloured > 0.2, f"screenshot shows no figures: {coloured:.0%} of its rows coloured"
print(f"screenshot: {inked:.0%} of the rows drawn on, {coloured:.0%} coloured")
EOF
echo "report in the browser: $result, links and screenshot ok"
