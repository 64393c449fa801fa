# Sourced by every script that runs focal: FOCAL_BIN names the binary, with this one default
# (the release preset's build). Set FOCAL_BIN=/path/to/focal to run another.
#   . "$(dirname "${BASH_SOURCE[0]}")/../focal_bin.sh"     (from scripts/<group>/)
# focal_root: the repository root.
focal_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
FOCAL_BIN=${FOCAL_BIN:-$focal_root/build/release/apps/focal/focal}

# require_focal_bin: fails with a message when there is no binary at FOCAL_BIN.
require_focal_bin() {
  [[ -x $FOCAL_BIN ]] || {
    echo "$(basename "$0"): no focal binary at $FOCAL_BIN (build first, or set FOCAL_BIN)" >&2
    exit 1
  }
}
