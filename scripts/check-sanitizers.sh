#!/usr/bin/env bash
# Builds sidestep with AddressSanitizer, UndefinedBehaviorSanitizer and
# -fsanitize=float-cast-overflow into build-sanitize/ and runs the tests under them; any
# report fails the test that caused it (no recovery), and so the script.
#   scripts/check-sanitizers.sh          the tracker, planner and sim tests and the fuzz
#                                        regression corpora (what .ci/run runs)
#   scripts/check-sanitizers.sh --all    the whole test suite
# The one suppression (scripts/lsan.supp) is Mesa's own leak, shown first by scripts/osmesa_leak.c.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
source scripts/sanitize-env.sh
build=build-sanitize
scope=${1:-}

# 1. The suppressed leak is Mesa's: the 10-line C program leaks without the suppression, not with it.
mkdir -p "$build"
gcc -fsanitize=address -g scripts/osmesa_leak.c -o "$build/osmesa_leak" $(pkg-config --cflags --libs osmesa)
if LSAN_OPTIONS=detect_leaks=1 ASAN_OPTIONS=detect_leaks=1 "$build/osmesa_leak" 2>/dev/null; then
  echo "check-sanitizers: OSMesa no longer leaks; drop scripts/lsan.supp" >&2
  exit 1
fi
"$build/osmesa_leak"
echo "check-sanitizers: OSMesa's own leak confirmed (scripts/osmesa_leak.c) and suppressed"

# 2. Build and test.
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$SANITIZE_FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow"
if [ "$scope" = "--all" ]; then
  cmake --build "$build" -j2
  ctest --test-dir "$build" -j2 --output-on-failure
else
  cmake --build "$build" -j2 --target test_tracker test_planner test_sim \
    fuzz_scenario fuzz_leg_tracker fuzz_carmen fuzz_record fuzz_trials
  ctest --test-dir "$build" -j2 --output-on-failure -R '^(tracker|planner|sim|fuzz)/'
fi
echo "check-sanitizers: passed (${scope:-tracker, planner, sim and fuzz corpora})"
