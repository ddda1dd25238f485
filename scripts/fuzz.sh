#!/usr/bin/env bash
# Fuzzes sidestep's parsers (tests/fuzz: scenario, leg_tracker, carmen, record, trials)
# under ASan, UBSan and -fsanitize=float-cast-overflow.
#   scripts/fuzz.sh [--engine libfuzzer|builtin] [--runs N] [--max-time S] [--seed S] [TARGET...]
#       a campaign of N executions per target (default 1000000; --max-time stops a target
#       after S seconds, whichever comes first) from seeds made now: the
#       regression corpus, scenarios/*.yaml, and small slices of ../shared (or
#       $SIDESTEP_SHARED_DIR) and results/.
#   scripts/fuzz.sh --smoke SECONDS [--engine ...] [TARGET...]
#       each target for SECONDS on its regression corpus only (what .ci/run runs).
#   --build DIR: use the targets already built in DIR, as they are, with the engine DIR was
#       configured for (e.g. build/, the Release tree: builtin, crashes and hangs only).
# Engines: libfuzzer (clang, coverage-guided; installs Debian 12's clang and libclang-rt-14-dev,
# which holds libFuzzer and the sanitizer runtimes, if missing) builds into build-fuzz/ at -O2; builtin (tests/fuzz/driver.cpp, seeded mutations, gcc)
# builds into build-sanitize/, the tree scripts/check-sanitizers.sh uses. Default: libfuzzer
# when clang++ is installed, else builtin. A crash, a leak, an escaped exception or an input
# slower than 1 s fails the run; its input lands in BUILD/fuzz-artifacts/. Add it to
# tests/fuzz/corpus/TARGET/ so CTest replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitize-env.sh

engine="" runs=1000000 seed=1 smoke="" targets=() build="" max_time=0 prebuilt=""
while [ $# -gt 0 ]; do
  case "$1" in
    --engine) engine=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --max-time) max_time=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --smoke) smoke=$2; shift 2 ;;
    --build) build=$2; prebuilt=1; shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(scenario leg_tracker carmen record trials)
if [ -n "$build" ]; then
  engine=builtin
  grep -q '^SIDESTEP_LIBFUZZER:BOOL=ON' "$build/CMakeCache.txt" && engine=libfuzzer
elif [ -z "$engine" ]; then
  if command -v clang++ >/dev/null; then engine=libfuzzer; else engine=builtin; fi
fi

libfuzzer_flags=(-rss_limit_mb=2048 -print_final_stats=1)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
fuzz_targets=()
for t in "${targets[@]}"; do fuzz_targets+=("fuzz_$t"); done
bash scripts/install-deps.sh
if [ -n "$build" ]; then
  extra=()
  [ "$engine" = builtin ] || extra=("${libfuzzer_flags[@]}")
elif [ "$engine" = libfuzzer ]; then
  missing=()
  for p in clang libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
  build=build-fuzz
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DSIDESTEP_LIBFUZZER=ON -DCMAKE_CXX_FLAGS="$SANITIZE_FLAGS -O2 -fsanitize=fuzzer-no-link" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" >/dev/null
  extra=("${libfuzzer_flags[@]}")
else
  build=build-sanitize
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug "${launcher[@]}" -DSIDESTEP_LIBFUZZER=OFF \
    -DCMAKE_CXX_FLAGS="$SANITIZE_FLAGS" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" >/dev/null
  extra=()
fi
[ -n "$prebuilt" ] || cmake --build "$build" -j2 --target "${fuzz_targets[@]}"
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"

# Seeds for a campaign, made fresh each time (nothing from ../shared is copied into the repo).
make_seeds() {
  local t=$1 dir=$2 shared=${SIDESTEP_SHARED_DIR:-../shared}/data/real
  cp tests/fuzz/corpus/"$t"/* "$dir"/
  case "$t" in
    scenario)
      for f in scenarios/*.yaml; do
        cp "$f" "$dir/$(basename "$f")"
        { cat "$f"; printf '#--\nobstacles.0.speed=1.2\nrobot.max_v=0.5\n'; } >"$dir/set-$(basename "$f")"
      done ;;
    leg_tracker)
      for seq in "$shared"/leg-tracker/*/; do
        [ -f "$seq/meta.json" ] || continue
        local name; name=$(basename "$seq")
        { cat "$seq/meta.json"; printf '\n#--\n'; head -n 8 "$seq/scans_000.csv"
          if [ -f "$seq/odom.csv" ]; then printf '#--\n'; head -n 8 "$seq/odom.csv"; fi
          if [ -f "$seq/gt_people.csv" ]; then printf '#--\n'; head -n 8 "$seq/gt_people.csv"; fi
        } >"$dir/shared-$name"
      done ;;
    carmen)
      [ -f "$shared/intel-carmen/intel-corrected.log" ] &&
        grep -m 6 -E '^(FLASER|ODOM|PARAM)' "$shared/intel-carmen/intel-corrected.log" >"$dir/shared-intel" ;;
    record)
      if [ -x build/sidestep ]; then
        build/sidestep run scenarios/person.yaml --set time_limit_s=0.3 --record "$dir/person.jsonl" >/dev/null 2>&1 || true
      fi ;;
    trials)
      for f in results/*/trials.jsonl; do
        { head -n 3 "$f"; printf '#--\n'; cat "$(dirname "$f")/experiment.json"; } >"$dir/results-$(basename "$(dirname "$f")")"
      done ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  bin="$build/fuzz/fuzz_$t"
  if [ -n "$smoke" ]; then
    args=(-max_total_time="$smoke" -timeout=1 -seed="$seed" -artifact_prefix="$artifacts/$t-")
    if [ "$engine" = libfuzzer ]; then
      work=$(mktemp -d); cp tests/fuzz/corpus/"$t"/* "$work"/
      "$bin" "${args[@]}" "${extra[@]}" "$work" >"$artifacts/$t.log" 2>&1 || status=1
      rm -rf "$work"
    else
      "$bin" "${args[@]}" -runs=1000000000 tests/fuzz/corpus/"$t" >"$artifacts/$t.log" 2>&1 || status=1
    fi
  else
    seeds="$build/fuzz-seeds/$t"
    rm -rf "$seeds"; mkdir -p "$seeds"
    make_seeds "$t" "$seeds"
    nseeds=$(ls "$seeds" | wc -l)
    "$bin" -runs="$runs" -max_total_time="$max_time" -seed="$seed" -timeout=1 -artifact_prefix="$artifacts/$t-" "${extra[@]}" "$seeds" \
      >"$artifacts/$t.log" 2>&1 || status=1
    if [ "$engine" = libfuzzer ] && [ $status -eq 0 ]; then
      # libFuzzer times inputs in whole seconds; replaying the grown corpus file by file gives ms.
      find "$seeds" -type f -print0 | xargs -0 "$bin" -timeout=1 "${extra[@]}" >"$artifacts/$t-replay.log" 2>&1 || status=1
      slowest=$(sed -n 's/^Executed \(.*\) in \([0-9]*\) ms$/\2 \1/p' "$artifacts/$t-replay.log" | sort -n | tail -n 1)
      echo "corpus of $(ls "$seeds" | wc -l) inputs replayed, slowest ${slowest%% *} ms (${slowest#* })" >>"$artifacts/$t.log"
    fi
  fi
  result=$(grep -E '^#DONE|stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb|^Done [0-9]+ runs|^corpus of' \
    "$artifacts/$t.log" | tr '\n' ' ' || true)
  echo "fuzz.sh: $t ($engine, ${nseeds:-$(ls tests/fuzz/corpus/"$t" | wc -l)} seeds): ${result:-FAILED, see $artifacts/$t.log}"
  if [ $status -ne 0 ]; then tail -n 30 "$artifacts/$t.log" >&2; break; fi
done
exit $status
