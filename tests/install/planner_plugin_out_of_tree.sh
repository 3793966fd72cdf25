#!/usr/bin/env bash
# Installs Junction into a temporary prefix, builds examples/planner-plugin against the installed
# package, lists its planner and runs it in `junction compare` beside PP; the plugin's runs must
# pass the independent validator.
set -euo pipefail
source_dir="$1"
build_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/examples/planner-plugin" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/plugin" >/dev/null
plugin="$work/plugin/libone_by_one.so"
junction="$work/prefix/bin/junction"
listed="$("$junction" --plugin "$plugin" list planners -v)"
grep -q "example.one-by-one" <<<"$listed"
grep -q "order=scenario" <<<"$listed"
"$junction" --plugin "$plugin" compare --scenario paper-1 --planners 'example.one-by-one:order=reversed,PP' \
    --time 2 --runs 2 --out "$work/cmp" >/dev/null
cat "$work/cmp/runs.csv"
# Both runs of the plugin's planner are solved and validated (columns: ..., solved, validated, ...).
test "$(grep -c '^paper-1,2,example.one-by-one:order=reversed,[01],Exact solution,1,1,' "$work/cmp/runs.csv")" -eq 2
