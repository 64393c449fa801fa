#!/usr/bin/env bash
# GL backend frame times on a machine with an NVIDIA GPU and EGL (no X needed): installs the
# Debian packages, builds release, and times `focal bench --renderer gl` on the demo and the
# two real scenes at 512x512 without DOF, in paper mode and in calibrated mode; prints one
# table. Meant to finish in under 5 minutes.
#
# Falls back to timing `focal render --renderer gl` (best of 3 whole runs: process start,
# volume load, context creation and upload included) while `focal bench` does not exist.
#
# Environment: SIZE (512), FRAMES (20), BUILD_DIR (build/gpu-bench), SKIP_DEPS=1 to skip
# apt-get, FOCAL_BIN=path/to/focal to skip the build. The log starts with the GL device that
# renders (FOCAL_GL_VERBOSE=1).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
size=${SIZE:-512}
frames=${FRAMES:-20}
build=${BUILD_DIR:-build/gpu-bench}

log() { printf '== %s\n' "$*" >&2; }

if [ "${SKIP_DEPS:-0}" != 1 ]; then
  log "installing dependencies"
  bash scripts/setup/install-deps.sh >&2
fi
if command -v nvidia-smi > /dev/null; then
  log "GPU: $(nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | head -1)"
else
  log "nvidia-smi not found: the GL backend may run on Mesa (llvmpipe), check the device line below"
fi

if [ -n "${FOCAL_BIN:-}" ]; then
  focal=$FOCAL_BIN
  mkdir -p "$build"
else
  log "building release in $build"
  mkdir -p "$(dirname "$build")"
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOCAL_BUILD_TESTS=OFF -DFOCAL_BUILD_BENCH=OFF \
    -DFOCAL_BUILD_VIEWER=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
  cmake --build "$build" --target focal_app -j"$(nproc)" > "$build.build.log" 2>&1 || { tail -50 "$build.build.log" >&2; exit 1; }
  focal="$build/apps/focal/focal"
fi

scenes=("--demo" "scenes/chest-ct.json" "scenes/mri-head.json")
names=("demo" "chest-ct" "mri-head")
modes=("no-dof" "paper" "calibrated")
mode_flags() {
  case "$1" in
  no-dof) echo "--no-dof" ;;
  paper) echo "--dof --dof-mode paper" ;;
  calibrated) echo "--dof --dof-mode calibrated" ;;
  esac
}

FOCAL_GL_VERBOSE=1 "$focal" render --demo --renderer gl --size 16 -q -o "$build/device-check.png" 2>&1 |
  sed 's/^focal gl: /== GL device: /' >&2

has_bench=0
if "$focal" bench --help 2>&1 | grep -q -- "--frames"; then has_bench=1; fi

# median frame time in ms from `focal bench --json` output, whatever the exact key name
median_ms() {
  python3 -c '
import json, sys
doc = json.loads(sys.stdin.read())
def walk(o, path=""):
    if isinstance(o, dict):
        for k, v in o.items():
            yield from walk(v, path + "." + k.lower())
    elif isinstance(o, list):
        for v in o:
            yield from walk(v, path)
    elif isinstance(o, (int, float)):
        yield path, float(o)
found = [(p, v) for p, v in walk(doc) if "median" in p]
ms = [v for p, v in found if p.endswith("ms") or "_ms" in p]
s = [v * 1000 for p, v in found if p.endswith("_s") or p.endswith("seconds")]
print("%.2f" % (ms or s or [float("nan")])[0])
'
}

# fallback: best of 3 whole `focal render` runs, in ms
render_ms() {
  local best=""
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s%N)
    "$focal" render "$@" -q -o "$build/bench.png"
    t1=$(date +%s%N)
    local ms=$(((t1 - t0) / 1000000))
    if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
  done
  echo "$best"
}

declare -A result
for i in "${!scenes[@]}"; do
  scene=${scenes[$i]}
  if [ "$scene" != "--demo" ] && [ ! -f "$scene" ]; then
    log "skipping ${names[$i]}: $scene not found"
    continue
  fi
  for mode in "${modes[@]}"; do
    # shellcheck disable=SC2046
    args=($scene --renderer gl --size "$size" $(mode_flags "$mode"))
    log "${names[$i]} $mode"
    if [ "$has_bench" = 1 ]; then
      result["${names[$i]}/$mode"]=$("$focal" bench "${args[@]}" --frames "$frames" --json | median_ms)
    else
      result["${names[$i]}/$mode"]=$(render_ms "${args[@]}")
    fi
  done
done

unit="median frame, ms ($frames frames, focal bench)"
[ "$has_bench" = 1 ] || unit="best of 3 focal render runs, ms, load + upload included (focal bench missing)"
printf '\nGL backend, %sx%s, %s\n' "$size" "$size" "$unit"
printf '%-10s %12s %12s %12s %10s %10s\n' scene no-dof paper calibrated paper/no calib/no
for name in "${names[@]}"; do
  [ -n "${result[$name/no-dof]:-}" ] || continue
  n=${result[$name/no-dof]} p=${result[$name/paper]} c=${result[$name/calibrated]}
  printf '%-10s %12s %12s %12s %10s %10s\n' "$name" "$n" "$p" "$c" \
    "$(awk -v a="$p" -v b="$n" 'BEGIN { printf "%.2fx", a / b }')" \
    "$(awk -v a="$c" -v b="$n" 'BEGIN { printf "%.2fx", a / b }')"
done
