#!/usr/bin/env bash
# The layers of docs/architecture.md, checked on the tree: no file includes a layer above its own,
# the scenario and lattice layers include no OMPL, and their libraries do not link it.
set -euo pipefail
src="$1"
build="$2"
fail=0
# folder | include prefixes it must not use
check() {
  local folder="$1"
  shift
  for banned in "$@"; do
    if hits=$(grep -rn --include='*.cpp' --include='*.h' "#include [<\"]$banned" "$src/$folder"); then
      echo "layer violation in $folder (includes $banned):"
      echo "$hits"
      fail=1
    fi
  done
}
framework_up=(junction/framework/study/ junction/optimizers/ junction/problems/ junction/planners/ ompl/)
check framework/src "${framework_up[@]}"
check framework/include "${framework_up[@]}"
check framework/study junction/optimizers/ junction/problems/ junction/planners/ ompl/
check optimizers junction/framework/study/ junction/problems/ junction/planners/ ompl/
check problems/src junction/problems/lattice/ junction/planners/ ompl/
check problems/include/junction/problems junction/problems/lattice/ junction/planners/ ompl/
check planners/scenario junction/planners/lattice/ junction/problems/ junction/framework/study/ ompl/
check planners/lattice junction/problems/ junction/framework/study/ ompl/
for f in "$src"/planners/scenario/src/*.cpp "$src"/planners/scenario/include/junction/planners/scenario/*.h \
         "$src"/planners/lattice/src/*.cpp "$src"/planners/lattice/include/junction/planners/lattice/*.h; do
  if grep -n '#include "junction/planners/[A-Z]' "$f"; then
    echo "layer violation: $f includes the OMPL planners layer"
    fail=1
  fi
done
check planners/src junction/problems/
check planners/include junction/problems/
for lib in planners/scenario/libjunction_scenario.so planners/lattice/libjunction_lattice.so \
           framework/libjunction_framework.so framework/libjunction_study.so; do
  path=$(ls "$build/$lib"* 2>/dev/null | head -1)
  [ -n "$path" ] || { echo "missing library $build/$lib"; fail=1; continue; }
  if ldd "$path" | grep -i ompl; then
    echo "$lib links OMPL"
    fail=1
  fi
done
# MPI lives in its own optional library (framework/study/mpi): the study library never links it.
study_lib=$(ls "$build"/framework/libjunction_study.so* 2>/dev/null | head -1)
if [ -n "$study_lib" ] && ldd "$study_lib" | grep -i libmpi; then
  echo "framework/libjunction_study.so links MPI"
  fail=1
fi
[ "$fail" = 0 ] && echo "layers: no include runs up a layer; scenario, lattice, framework and study link no OMPL"
exit "$fail"
