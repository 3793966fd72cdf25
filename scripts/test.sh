#!/usr/bin/env bash
# Installs what is missing, builds Junction (Release) and runs every test under ctest; then builds
# the tests of the layers without OMPL (framework, optimizers, problems, scenario, lattice) with
# AddressSanitizer + UBSan and runs them too
# (SANITIZE=0 skips that part); then builds the libFuzzer targets with clang (ASan + UBSan) and runs
# each for 30 s, all five at once (FUZZ=0 skips that part; docs/reliability.md).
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
if [ "${FUZZ:-1}" != 0 ]; then
  CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=Sanitize -DJUNCTION_FUZZ=ON >/dev/null
  cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_scenario fuzz_solution fuzz_results fuzz_study fuzz_commonroad
  fuzz() {
    local corpus
    corpus="$(mktemp -d)"
    cp "$root/tests/fuzz/corpus/$1/"* "$corpus/"
    (cd "$corpus" && "$root/build-fuzz/tests/fuzz/fuzz_$1" -max_total_time="${FUZZ_SECONDS:-30}" -timeout=10 \
      -rss_limit_mb=2048 -dict="$root/tests/fuzz/$1.dict" "$corpus" "$root/tests/fuzz/regressions/$1" >"$corpus.log" 2>&1) ||
      { tail -40 "$corpus.log"; echo "fuzz_$1 found an input: see docs/reliability.md"; return 1; }
    tail -1 "$corpus.log"
  }
  # All five at once: each still fuzzes for its 30 s of wall time, and CI stays under 20 minutes.
  fuzz scenario & a=$!; fuzz solution & b=$!; fuzz results & c=$!; fuzz study & d=$!; fuzz commonroad & e=$!
  wait $a; wait $b; wait $c; wait $d; wait $e
fi
