#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: check the C++ formatting (seconds: a formatting
# difference fails before the long build), install what is missing, build (release),
# render the demo and run every test (CTest, all labels, GPU tests on Mesa llvmpipe); then
# the core, camera, volume, render, io and cpu modules again under ASan + UBSan and a short fuzz
# smoke run of every libFuzzer target (docs/robustness.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# first, before anything slow (only a machine without clang-format installs the packages first)
if ! command -v clang-format > /dev/null; then bash scripts/install-deps.sh; fi
bash scripts/check-format.sh
bash scripts/check-layers.sh
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/apps/focal/focal render --demo -o build/release/demo.png
ctest --preset release

# Sanitizers: only the test executables of those modules are built in the asan tree (a
# module without tests yet, e.g. volume, has no target).
cmake --preset asan
asan_targets=()
for module in core camera volume render io cpu; do
  if ninja -C build/asan -t query "${module}_tests" > /dev/null 2>&1; then asan_targets+=("${module}_tests"); fi
done
cmake --build --preset asan --target "${asan_targets[@]}"
ctest --preset asan -L 'core|camera|volume|render|io|cpu'

# Fuzz smoke run: ~6 s per target on the committed seed corpora (scripts/fuzz.sh SECONDS).
bash scripts/fuzz.sh "${FOCAL_FUZZ_SECONDS:-6}"
