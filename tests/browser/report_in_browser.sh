#!/usr/bin/env bash
# The HTML reports rendered by a real browser (Debian's chromium, headless): for `ergopop run`,
# `ergopop validate` and `ergopop torques`, every <svg> of the file is in the rendered DOM with drawn (non-empty) paths, the page
# logs nothing to the console (no error, no refused request: the page's policy forbids every request), and
# a screenshot is taken.
#   usage: report_in_browser.sh ERGOPOP_EXE OUT_DIR
set -euo pipefail

exe=$1
out=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "FAIL: chromium not found (scripts/install_deps.sh installs Debian's chromium)" >&2
  exit 1
fi
rm -rf "$out"
mkdir -p "$out"

"$exe" run drilling --workers 20000 --quiet --report "$out/run.html" >/dev/null
"$exe" validate --cohorts 2000 --quiet --report "$out/validate.html" >/dev/null
"$exe" torques studies/clips/assembly_cycle.csv --report "$out/torques.html" >/dev/null

status=0
fail() {
  echo "FAIL: $*" >&2
  status=1
}

for page in run validate torques; do
  html="$out/$page.html"
  # A fresh profile per invocation, so that nothing a previous run left changes what the browser does.
  flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
    --disable-component-update --disable-sync --hide-scrollbars --enable-logging=stderr --v=0)
  timeout 90 "$browser" "${flags[@]}" --user-data-dir="$out/profile-$page-dom" --dump-dom "file://$html" \
    >"$out/$page.dom" 2>"$out/$page.dom.log" || fail "$page: chromium --dump-dom failed"
  timeout 90 "$browser" "${flags[@]}" --user-data-dir="$out/profile-$page-shot" --window-size=1200,2600 \
    --screenshot="$out/$page.png" "file://$html" >/dev/null 2>"$out/$page.shot.log" ||
    fail "$page: chromium --screenshot failed"

  expected=$(grep -o '<svg' "$html" | wc -l)
  rendered=$(grep -o '<svg' "$out/$page.dom" | wc -l)
  [ "$expected" -gt 0 ] || fail "$page: the report has no <svg>"
  [ "$rendered" -eq "$expected" ] || fail "$page: $rendered <svg> in the rendered DOM, $expected in the file"
  # Each rendered <svg> draws data (a series, bars, a band, or the posture's segments), not axes alone, and
  # no path is empty.
  undrawn=$(awk 'BEGIN { RS = "<svg"; n = 0 }
    NR > 1 && $0 !~ /<path class="(series|bars|band|segments)"[^>]* d="M/ { n++ } END { print n }' "$out/$page.dom")
  [ "$undrawn" -eq 0 ] || fail "$page: $undrawn <svg> without drawn data"
  if grep -q ' d=""' "$out/$page.dom"; then fail "$page: an empty path"; fi
  if grep -h 'CONSOLE' "$out/$page.dom.log" "$out/$page.shot.log"; then fail "$page: the page logged to the console"; fi
  [ -s "$out/$page.png" ] || fail "$page: no screenshot"
  [ "$(head -c 8 "$out/$page.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$page: not a PNG"
  echo "$page: $rendered figures rendered, screenshot $out/$page.png"
done
exit $status
