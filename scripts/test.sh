#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: check the C++ formatting, the layering and the
# sizes of files and functions (seconds: they fail before the long builds), install what is missing, build (release), render the demo
# and run every test (CTest, all labels: GPU tests on Mesa llvmpipe, Python, the README's
# commands); then one clang tree with ASan + UBSan builds every test module but Python and the
# libFuzzer targets, runs those tests and a short fuzz smoke run of every target
# (docs/robustness.md "Sanitizers in CI"). Prints how long each stage took.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

stages=()
stage_start=$SECONDS
# stage NAME: closes the stage that started at the previous call (or at the start)
stage() {
  stages+=("$(printf '%-22s %5d s' "$1" $((SECONDS - stage_start)))")
  stage_start=$SECONDS
}
summary() {
  echo
  echo "test.sh stages (seconds):"
  printf '  %s\n' "${stages[@]}"
  printf '  %-22s %5d s\n' total "$SECONDS"
}
trap summary EXIT

# first, before anything slow (only a machine without clang-format installs the packages first)
if ! command -v clang-format > /dev/null; then bash scripts/setup/install-deps.sh; fi
bash scripts/checks/check-format.sh
bash scripts/checks/check-layers.sh
python3 scripts/checks/check-sizes.py
bash scripts/checks/check-cmake-sources.sh
bash scripts/setup/install-deps.sh
stage "checks, packages"

cmake --preset release
cmake --build --preset release
stage "release build"
(unset FOCAL_BIN && . scripts/focal_bin.sh && "$FOCAL_BIN" render --demo -o build/release/demo.png) # the binary just built
ctest --preset release
stage "release tests"

cmake --preset san
cmake --build --preset san
stage "sanitizer build"
# The fuzz smoke run (~6 s per target on the committed seed corpora, scripts/checks/fuzz.sh SECONDS)
# runs beside the sanitizer tests: its length is set in seconds, not in work, so it takes no
# longer for sharing the cores. Its output follows the tests'.
fuzz_log=build/san/fuzz-smoke.log
bash scripts/checks/fuzz.sh "${FOCAL_FUZZ_SECONDS:-6}" > "$fuzz_log" 2>&1 &
fuzz_pid=$!
san_status=0
ctest --preset san || san_status=$?
fuzz_status=0
wait "$fuzz_pid" || fuzz_status=$?
cat "$fuzz_log"
stage "sanitizer tests, fuzz"
[ "$san_status" -eq 0 ] || { echo "test.sh: sanitizer tests failed" >&2; exit "$san_status"; }
[ "$fuzz_status" -eq 0 ] || { echo "test.sh: fuzz smoke run found something (above)" >&2; exit "$fuzz_status"; }
