#!/usr/bin/env bash
# The report as a person sees it, in headless Chromium: a quick reproduce of a few claims, a
# screenshot and a PDF of its page, and a check from the DOM (tests/browser/report_check.html)
# that every image and link resolves, that nothing overflows an 800 px window and that no script
# error was raised. Usage: report_browser_test.sh SOURCE_DIR BUILD_DIR [KEEP_DIR]
set -euo pipefail
source "$(dirname "$0")/browser_common.sh"
"$build_dir/footlab" reproduce --scale quick --jobs 2 --out "$scratch/report" \
  --only flea-greedy --only thm-4.3.1-empirical --only transition-model --only eq-4.23 >/dev/null 2>&1
cp "$source_dir/tests/browser/report_check.html" "$scratch/check.html"

# A throw-away profile, no sandbox (CI runs as root), no network, file access for the checker.
flags=(--headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$scratch/profile"
       --allow-file-access-from-files --enable-logging=stderr --v=0 --proxy-server=127.0.0.1:9)
"$browser" "${flags[@]}" --virtual-time-budget=15000 --window-size=1000,1000 --dump-dom \
  "file://$scratch/check.html" >"$scratch/dom.html" 2>"$scratch/browser.log" || true
"$browser" "${flags[@]}" --window-size=1200,2400 --screenshot="$scratch/report.png" \
  "file://$scratch/report/index.html" >/dev/null 2>>"$scratch/browser.log" || true
"$browser" "${flags[@]}" --no-pdf-header-footer --print-to-pdf="$scratch/report.pdf" \
  "file://$scratch/report/index.html" >/dev/null 2>>"$scratch/browser.log" || true
[ -n "$keep" ] && mkdir -p "$keep" && cp "$scratch/report.png" "$scratch/report.pdf" "$scratch/dom.html" "$scratch/browser.log" "$keep/" 2>/dev/null

status=0
[ "$(head -c 8 "$scratch/report.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
  { echo "no PNG screenshot of the report" >&2; status=1; }
[ "$(head -c 5 "$scratch/report.pdf" 2>/dev/null)" = "%PDF-" ] || { echo "no PDF of the report" >&2; status=1; }
result=$(sed -n 's:.*<pre id="result">\(.*\)</pre>.*:\1:p' "$scratch/dom.html")
echo "DOM check: $result"
case "$result" in
  *'"problems":[]'*) ;;
  "" | pending) echo "the DOM check did not run" >&2; status=1 ;;
  *) echo "the report has problems (above)" >&2; status=1 ;;
esac
# Console errors of the report page itself (the checker's own frame is not the report).
if grep -E 'CONSOLE.*(Uncaught|Error)' "$scratch/browser.log" | grep -v check.html >&2; then
  echo "the report page raised console errors" >&2
  status=1
fi
images=$(echo "$result" | sed -n 's/.*"images":\([0-9]*\).*/\1/p')
[ "${images:-0}" -gt 0 ] || { echo "the checker saw no image in the report" >&2; status=1; }
exit $status
