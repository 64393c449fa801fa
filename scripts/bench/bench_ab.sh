#!/usr/bin/env bash
# Before/after timing of `focal` binaries on one scene, in one run: ROUNDS rounds, each running
# every binary once in turn (`focal bench SCENE --json --frames FRAMES`, all three modes), then
# one line per binary with the minimum over rounds of each mode's minimum frame and the DOF
# ratios. On a shared machine whose speed drifts between rounds, the minimum over interleaved
# rounds compares binaries where a single pair of medians does not (docs/performance.md).
#
#   scripts/bench/bench_ab.sh ROUNDS SCENE BINARY...
#   scripts/bench/bench_ab.sh 4 scenes/chest-ct.json /tmp/focal_before build/release/apps/focal/focal
#
# Environment: FRAMES (3), GRADIENTS (on_the_fly | precomputed; on_the_fly), EXTRA (more
# `focal bench` arguments, word-split: EXTRA="--threads 1").
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
rounds=$1 scene=$2
shift 2
py=/usr/bin/python3 # the system python: json and nothing else needed
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for _ in $(seq "$rounds"); do
  for bin in "$@"; do
    # shellcheck disable=SC2086 # EXTRA is a list of arguments
    "$bin" bench "$scene" --json --frames "${FRAMES:-3}" --set "shading.gradients=\"${GRADIENTS:-on_the_fly}\"" \
      ${EXTRA:-} | "$py" -c 'import json, sys
d = json.load(sys.stdin)
print(sys.argv[1], " ".join("%s %.2f" % (m["mode"], m["min_ms"]) for m in d["modes"]))' "$bin" >> "$log"
  done
done
"$py" - "$log" << 'EOF'
import collections, sys
best = collections.OrderedDict()
for line in open(sys.argv[1]):
    fields = line.split()
    modes = best.setdefault(fields[0], {})
    for mode, ms in zip(fields[1::2], map(float, fields[2::2])):
        modes[mode] = min(modes.get(mode, ms), ms)
for binary, m in best.items():
    print("%-40s no_dof %7.1f  paper %7.1f (%.2fx)  calibrated %7.1f (%.2fx)" % (
        binary, m["no_dof"], m["paper"], m["paper"] / m["no_dof"], m["calibrated"],
        m["calibrated"] / m["no_dof"]))
EOF
