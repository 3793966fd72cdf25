#!/usr/bin/env bash
# Installs what is missing, builds Junction (Release) and runs every test under ctest; then builds
# with clang, AddressSanitizer and UBSan, the tests of the layers without OMPL (framework, optimizers,
# problems, scenario, lattice) and runs them (SANITIZE=0 skips that part), and in the same build the
# libFuzzer targets, each run for 30 s, all five at once (FUZZ=0 skips that part; docs/reliability.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)"
# One clang build serves both: ASan + UBSan, and libFuzzer's coverage instrumentation when fuzzing.
sanitize_targets=(test_framework test_optimizers test_problems test_scenario test_lattice)
fuzz_targets=(fuzz_scenario fuzz_solution fuzz_results fuzz_study fuzz_commonroad)
targets=()
[ "${SANITIZE:-1}" != 0 ] && targets+=("${sanitize_targets[@]}")
[ "${FUZZ:-1}" != 0 ] && targets+=("${fuzz_targets[@]}")
if [ ${#targets[@]} -gt 0 ]; then
  fuzz_option=OFF
  [ "${FUZZ:-1}" != 0 ] && fuzz_option=ON
  CXX=clang++ cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=Sanitize -DJUNCTION_FUZZ=$fuzz_option \
    -DJUNCTION_BUILD_PYTHON=OFF -DJUNCTION_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$root/build-sanitize" -j "$(nproc)" --target "${targets[@]}"
fi
if [ "${SANITIZE:-1}" != 0 ]; then
  for t in "${sanitize_targets[@]}"; do
    "$root/build-sanitize/tests/$t"
  done
fi
if [ "${FUZZ:-1}" != 0 ]; then
  fuzz() {
    local corpus
    corpus="$(mktemp -d)"
    cp "$root/tests/fuzz/corpus/$1/"* "$corpus/"
    (cd "$corpus" && "$root/build-sanitize/tests/fuzz/fuzz_$1" -max_total_time="${FUZZ_SECONDS:-30}" -timeout=10 \
      -rss_limit_mb=2048 -dict="$root/tests/fuzz/$1.dict" "$corpus" "$root/tests/fuzz/regressions/$1" >"$corpus.log" 2>&1) ||
      { tail -40 "$corpus.log"; echo "fuzz_$1 found an input: see docs/reliability.md"; return 1; }
    tail -1 "$corpus.log"
  }
  # All five at once: each still fuzzes for its 30 s of wall time, and CI stays under 20 minutes.
  fuzz scenario & a=$!; fuzz solution & b=$!; fuzz results & c=$!; fuzz study & d=$!; fuzz commonroad & e=$!
  wait $a; wait $b; wait $c; wait $d; wait $e
fi
