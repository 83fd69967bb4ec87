#!/usr/bin/env bash
# Builds the whole test suite and the libFuzzer targets with clang + AddressSanitizer +
# UndefinedBehaviorSanitizer in ./build-sanitize, runs ctest on it (every report is fatal), then runs
# each fuzzer for a fixed time on a scratch copy of its seeds. CI runs it after the README's test
# command (.ci/run); docs/conventions.md, "Sanitizers and fuzzing", has the policy. The libraries
# (PLIANT_UNITY_LIBRARIES) and the tests (PLIANT_UNITY_TESTS: one executable per test folder and
# OMPL_LEAKS/LIBS group instead of one per file, same ctest names) are unity builds, which saves
# most of the instrumented template code; every test folder must therefore compile as one TU.
#   scripts/sanitize.sh
#   PLIANT_SKIP_APT=1            packages already present (no apt-get)
#   PLIANT_SANITIZE_DIR=dir      build directory (default build-sanitize)
#   PLIANT_FUZZ_SECONDS=N        time per fuzzer (default 30; 0 skips fuzzing)
#   PLIANT_SKIP_TESTS=1          build and fuzz only
#   PLIANT_CMAKE_ARGS="..."      extra configure arguments
#   PLIANT_KEEP_GOING=1          build what compiles, test and fuzz that, fail at the end
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

# clang-14 (compiler), libclang-rt-14-dev (the ASan/UBSan/LSan runtimes and libFuzzer's
# libclang_rt.fuzzer*.a), llvm-14 (llvm-symbolizer: reports with file:line).
packages=(clang-14 libclang-rt-14-dev llvm-14)
scripts/install_packages.sh sanitize "${packages[@]}"

build_dir="${PLIANT_SANITIZE_DIR:-build-sanitize}"
[[ "$build_dir" = /* ]] || build_dir="$root/$build_dir"
fuzz_seconds="${PLIANT_FUZZ_SECONDS:-30}"
stage_start=$SECONDS
script_start=$SECONDS
summary=()
stage_done() {  # $1 = name; prints and records the stage's wall time
  local t=$((SECONDS - stage_start))
  summary+=("$(printf '%-8s %4d s' "$1" "$t")")
  echo "sanitize: stage $1 took ${t} s"
  stage_start=$SECONDS
}

# Every sanitizer report fails the run: ASan and LSan exit non-zero, UBSan aborts the process
# (-fno-sanitize-recover=all in CMakeLists.txt). LeakSanitizer needs ptrace; it works in our CI
# container. Suppressions are only for uninstrumented third-party code (test/sanitizers/); they match
# frames inside OMPL, built without frame pointers, which only DWARF unwinding of allocation stacks
# sees (fast_unwind_on_malloc=0; 12 frames reach the planner's solve()). That costs 1.3-1.7x on
# allocation-heavy tests, so ctest unwinds fast and only the tests that run those planners
# (pliant_add_test(... OMPL_LEAKS), test/CMakeLists.txt) and the fuzzers unwind with DWARF.
supp="$root/test/sanitizers"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_odr_violation=2:fast_unwind_on_malloc=1:malloc_context_size=12"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
export LSAN_OPTIONS="report_objects=0"
[[ -f "$supp/ubsan.supp" ]] && UBSAN_OPTIONS+=":suppressions=$supp/ubsan.supp"
[[ -f "$supp/lsan.supp" ]] && LSAN_OPTIONS+=":suppressions=$supp/lsan.supp"
[[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer

# shellcheck disable=SC2086
# -O1 -g1: fast enough to run the suite, line tables for the reports; asserts stay on (no NDEBUG).
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1" \
  -DPLIANT_BUILD_FUZZERS=ON -DPLIANT_SANITIZE=ON -DPLIANT_BUILD_TESTS=ON \
  -DPLIANT_UNITY_LIBRARIES=ON -DPLIANT_UNITY_TESTS=ON \
  -DPLIANT_BUILD_BENCHMARKS=OFF -DPLIANT_BUILD_EXAMPLES=OFF ${PLIANT_CMAKE_ARGS:-}
stage_done configure
build_failed=0
if [[ "${PLIANT_KEEP_GOING:-0}" == 1 ]]; then
  cmake --build "$build_dir" -j "$(nproc)" -- -k 0 || build_failed=1
else
  cmake --build "$build_dir" -j "$(nproc)"
fi
stage_done build

tests_failed=0
if [[ "${PLIANT_SKIP_TESTS:-0}" != 1 ]]; then
  if ((build_failed)); then
    ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 600 || tests_failed=1
  else
    ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 600
  fi
  stage_done ctest
fi

if ((fuzz_seconds > 0)); then
  export ASAN_OPTIONS="${ASAN_OPTIONS/fast_unwind_on_malloc=1/fast_unwind_on_malloc=0}"  # urdfdom's leak
  corpus=$(mktemp -d)
  trap 'rm -rf "$corpus"' EXIT
  fuzzers=(scenario_fuzzer grid_file_fuzzer urdf_fuzzer calibration_csv_fuzzer mesh_precheck_fuzzer)
  for f in "${fuzzers[@]}"; do mkdir -p "$corpus/$f"; done
  cp data/scenarios/*.cfg test/data/scenarios/*.cfg "$corpus/scenario_fuzzer/"
  cp test/fuzz/seeds/*.pgrid test/data/broken/*.pgrid "$corpus/grid_file_fuzzer/"
  cp test/data/urdf/*.urdf test/data/urdf/broken/*.urdf "$corpus/urdf_fuzzer/"
  cp test/fuzz/seeds/*.csv "$corpus/calibration_csv_fuzzer/"
  cp test/data/meshes/*.ply test/data/meshes/*.dae test/data/broken/*.ply "$corpus/mesh_precheck_fuzzer/"
  # Two fuzzers at a time (one core each), each for fuzz_seconds; any crash, leak, timeout or
  # sanitizer report fails.
  failed=0
  run_one() {
    (cd "$corpus" && "$build_dir/test/fuzz/$1" "$corpus/$1" -max_total_time="$fuzz_seconds" \
      -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$corpus/$1-" \
      >"$corpus/$1.log" 2>&1)
  }
  report() {
    if (($2 == 0)); then
      echo "sanitize: $1: $(grep -E '^stat::number_of_executed_units' "$corpus/$1.log" | awk '{print $2}') inputs, no finding"
    else
      failed=1
      echo "sanitize: $1 FAILED; its log and the input that failed:"
      tail -n 60 "$corpus/$1.log"
      for a in "$corpus/$1-"*; do [[ -f "$a" ]] && { echo "--- $a (base64)"; base64 "$a"; }; done
    fi
  }
  for ((i = 0; i < ${#fuzzers[@]}; i += 2)); do
    first=${fuzzers[$i]}
    second=${fuzzers[$((i + 1))]:-}
    run_one "$first" &
    pid=$!
    status2=0
    if [[ -n "$second" ]]; then run_one "$second" || status2=$?; fi
    status1=0
    wait "$pid" || status1=$?
    report "$first" "$status1"
    [[ -n "$second" ]] && report "$second" "$status2"
  done
  stage_done fuzz
  ((failed == 0)) || exit 1
fi

printf 'sanitize: %s\n' "${summary[@]}" "$(printf '%-8s %4d s' total $((SECONDS - script_start)))"
((build_failed == 0 && tests_failed == 0)) || { echo "sanitize: FAILED (build: $build_failed, tests: $tests_failed)"; exit 1; }
