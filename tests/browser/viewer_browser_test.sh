#!/usr/bin/env bash
# The 3D viewer as a person sees it, in headless Chromium with software WebGL (SwiftShader): a
# walk in front of the 5 cm bar, `footlab view` writes WALK.html, tests/browser/viewer_check.html
# checks it from the DOM (ready, no script error, canvas not blank, two slider positions two
# pictures, play advances), no console error, and two screenshots at two times differ.
# Usage: viewer_browser_test.sh SOURCE_DIR BUILD_DIR [KEEP_DIR]
set -euo pipefail
source "$(dirname "$0")/browser_common.sh"
"$build_dir/footlab" wpg sequence "$source_dir/examples/walk.json" --smooth -o "$scratch/TRAJ.csv" >/dev/null
"$build_dir/footlab" view "$scratch/TRAJ.csv" --env "$source_dir/examples/bar-5cm.json" -o "$scratch/WALK.html" \
  --gltf "$scratch/WALK.glb"
cp "$source_dir/tests/browser/viewer_check.html" "$scratch/check.html"

# A throw-away profile, no sandbox (CI runs as root), no network, file access for the checker,
# and WebGL on the CPU: Chromium 120+ offers SwiftShader only with --enable-unsafe-swiftshader.
flags=(--headless --no-sandbox --no-first-run --user-data-dir="$scratch/profile" --allow-file-access-from-files
       --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --v=0 --proxy-server=127.0.0.1:9
       --hide-scrollbars)
# Under a heavy load the virtual-time budget can end before the check does ("pending: <stage>"):
# up to three tries.
for try in 1 2 3; do
  "$browser" "${flags[@]}" --virtual-time-budget=300000 --window-size=1000,800 --dump-dom \
    "file://$scratch/check.html" >"$scratch/dom.html" 2>>"$scratch/browser.log" || true
  grep -q '<pre id="result">pending' "$scratch/dom.html" || break
done
for t in 2 9; do
  "$browser" "${flags[@]}" --virtual-time-budget=15000 --window-size=1200,800 --screenshot="$scratch/walk-t$t.png" \
    "file://$scratch/WALK.html#t=$t" >/dev/null 2>>"$scratch/browser.log" || true
done
[ -n "$keep" ] && mkdir -p "$keep" && cp "$scratch"/walk-t*.png "$scratch/dom.html" "$scratch/browser.log" "$scratch/WALK.html" "$keep/" 2>/dev/null

status=0
result=$(sed -n 's:.*<pre id="result">\(.*\)</pre>.*:\1:p' "$scratch/dom.html")
echo "DOM check: $result"
case "$result" in
  *'"problems":[]'*) ;;
  "" | pending*) echo "the DOM check did not finish" >&2; status=1 ;;
  *) echo "the viewer has problems (above)" >&2; status=1 ;;
esac
if grep -aE 'CONSOLE.*(Uncaught|Error|error)' "$scratch/browser.log" >&2; then
  echo "the viewer raised console errors" >&2
  status=1
fi
for t in 2 9; do
  [ "$(head -c 8 "$scratch/walk-t$t.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
    { echo "no screenshot at t = $t s" >&2; status=1; }
done
if cmp -s "$scratch/walk-t2.png" "$scratch/walk-t9.png"; then
  echo "the screenshots at t = 2 s and t = 9 s are the same picture" >&2
  status=1
fi
exit $status
