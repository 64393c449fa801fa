#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install what is missing, build (release),
# render the demo and run every test (CTest, all labels, GPU tests on Mesa llvmpipe).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/apps/focal/focal render --demo -o build/release/demo.png
ctest --preset release
