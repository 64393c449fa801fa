#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install what is missing, build (release) and
# render the built-in demo to demo.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup/install-deps.sh
cmake --preset release
cmake --build --preset release
unset FOCAL_BIN # the binary just built
. scripts/focal_bin.sh
"$FOCAL_BIN" render --demo -o demo.png
echo "demo: wrote $(pwd)/demo.png"
echo "demo: for the README's commands, put focal on PATH: export PATH=$(dirname "$FOCAL_BIN"):\$PATH"
