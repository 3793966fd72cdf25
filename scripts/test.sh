#!/usr/bin/env bash
# Installs what is missing, builds Junction (Release) and runs every test under ctest; then builds
# the tests of the layers without OMPL (framework, optimizers, problems, scenario, lattice) with
# AddressSanitizer + UBSan and runs them too
# (SANITIZE=0 skips that part).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)"
if [ "${SANITIZE:-1}" != 0 ]; then
  cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=Sanitize >/dev/null
  cmake --build "$root/build-sanitize" -j "$(nproc)" --target test_framework test_optimizers test_problems test_scenario test_lattice
  for t in test_framework test_optimizers test_problems test_scenario test_lattice; do
    [ -x "$root/build-sanitize/tests/$t" ] && "$root/build-sanitize/tests/$t"
  done
fi
