#!/usr/bin/env bash
# usage: viewer_folders_test.sh JUNCTION PYTHON TEST_DIR OUT_DIR
# `junction view` on a compare folder (the plans compare writes under plans/) and on a study folder
# (each record's best x planned again): several panels of one scenario on one clock, checked in
# headless Chromium (viewer_in_chromium.py --panels; exit 77 skips).
set -euo pipefail
junction=$1 python=$2 here=$3 out=$4
rm -rf "$out"
mkdir -p "$out"

# compare: two planners, one run each; every validated run has a plan that junction validate accepts.
"$junction" compare --scenario paper-3 --planners 'PP,dRRT*' --time 0.5 --runs 1 --out "$out/compare" >"$out/compare.log"
plans=$(find "$out/compare/plans" -name solution.json | sort)
test "$(echo "$plans" | wc -l)" -eq 2
for p in $plans; do "$junction" validate "$p" >/dev/null; done
test -f "$out/compare/plans/paper-3/dRRT_/run-0/solution.json"
"$junction" view "$out/compare" -o "$out/compare.html" | grep -q '(2 plans of paper-3)'

# study: two optimizers, two runs; view shows each optimizer's best run, or run 1 with --run 1.
cat >"$out/study.yaml" <<YAML
name: view
problems: ['lattice:scenario=paper-3']
optimizers: [rades, random-search]
runs: 2
budget: 8
YAML
"$junction" study "$out/study.yaml" -o "$out/study" >"$out/study.log"
"$junction" view "$out/study" -o "$out/study.html" | grep -q '(2 plans of paper-3)'
"$junction" view "$out/study" --run 1 -o "$out/study-run1.html" | grep -q '(2 plans of paper-3)'
grep -q '"label":"rades, run 1"' "$out/study-run1.html"
# --run means nothing for a solution file: a usage error.
status=0
"$junction" view "$(echo "$plans" | head -1)" --run 0 -o "$out/x.html" 2>"$out/run.err" || status=$?
test "$status" -eq 2 && grep -q -- '--run' "$out/run.err"

"$python" "$here/viewer_in_chromium.py" --panels "$out/compare.html" 2 "$out/screenshots-compare"
exec "$python" "$here/viewer_in_chromium.py" --panels "$out/study.html" 2 "$out/screenshots-study"
