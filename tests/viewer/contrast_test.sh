#!/usr/bin/env bash
# usage: contrast_test.sh JUNCTION PYTHON TEST_DIR OUT_DIR
# Draws every kind of picture and chart (scenario, solve's three pictures, compare's scatter, a
# report's gnuplot charts and lattice figures) and checks the WCAG contrast of every text against
# what is drawn under it (svg_contrast.py): at least 4.5, the level for normal text.
set -euo pipefail
junction=$1 python=$2 here=$3 out=$4
rm -rf "$out"
mkdir -p "$out"
"$junction" scenario grid-2x2-16 --svg "$out/grid-2x2-16.svg" >/dev/null
"$junction" solve --scenario paper-3 --fes 8 --seed 1 --out "$out/solve" >/dev/null
"$junction" compare --scenario paper-3 --planners PP --time 1 --runs 2 --out "$out/compare" >/dev/null
cat >"$out/study.yaml" <<YAML
name: contrast
problems: ['lattice:scenario=paper-3', 'sphere:dim=2']
optimizers: [rades, random-search, derand]
runs: 3
budget: 8
YAML
"$junction" study "$out/study.yaml" -o "$out/study" >/dev/null
"$junction" report "$out/study" -o "$out/report" >/dev/null
mapfile -t pictures < <(find "$out" -name '*.svg' | sort)
echo "${#pictures[@]} pictures"
test "${#pictures[@]}" -ge 8
exec "$python" "$here/svg_contrast.py" 4.5 "${pictures[@]}"
