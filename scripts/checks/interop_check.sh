#!/usr/bin/env bash
# Interop check: focal's readers against nibabel and pydicom on every public test
# volume in Debian's python3-nibabel and python3-pydicom packages (scripts/checks/interop_check.py).
# Installs the two packages with apt-get when `/usr/bin/python3 -c "import nibabel, pydicom"`
# fails, and says so: they are not in scripts/setup/debian-packages.txt because nibabel pulls in
# SciPy (~250 MB), too much for every CI run. Builds focal (release preset) if needed.
# Usage: scripts/checks/interop_check.sh [--verbose]    Exit status 1 when a file reads differently.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
py=/usr/bin/python3
if ! "$py" -c "import nibabel, pydicom" 2> /dev/null; then
  echo "== python3-nibabel / python3-pydicom missing: installing them with apt-get" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends python3-nibabel python3-pydicom >&2
fi
if [ -z "${FOCAL_BIN:-}" ]; then # the release build, built first
  cmake --preset release > /dev/null
  cmake --build --preset release --target focal_app > /dev/null
fi
. scripts/focal_bin.sh
"$py" -c "import nibabel, pydicom; print('nibabel', nibabel.__version__, '/ pydicom', pydicom.__version__)"
exec "$py" scripts/checks/interop_check.py "$FOCAL_BIN" "$@"
