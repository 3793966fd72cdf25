#!/usr/bin/env bash
# usage: viewer_test.sh JUNCTION PYTHON TEST_DIR OUT_DIR
# Solves paper-6 (writes plan.html), rewrites the page with `junction view`, and checks both the
# page and its drawing in headless Chromium (viewer_in_chromium.py; exit 77 skips).
set -euo pipefail
junction=$1 python=$2 here=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
"$junction" solve --scenario paper-6 --fes 30 --seed 1 --out "$out/solve" >"$out/solve.log"
test -s "$out/solve/plan.html"
"$junction" view "$out/solve/solution.json" -o "$out/view.html"
grep -q 'id="junction-data"' "$out/view.html"
if grep -Eq '(src|href)="(https?:)?//' "$out/solve/plan.html"; then
  echo "plan.html refers to an external resource" >&2
  exit 1
fi
exec "$python" "$here/viewer_in_chromium.py" "$out/solve/plan.html" "$out/solve/solution.json" "$out/screenshots"
