#!/usr/bin/env bash
# Speed at equal quality, in one run: focal's CPU backend (post-classified and pre-integrated,
# no DOF) and VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper, bench/vtk/vtk_compare.py),
# each at the sample distance that brings its image within TARGETS dB of its own converged image.
# Each renders the scene's camera at FACTORS × Δ (Δ: the scene's slice distance, or half the
# smallest spacing) and at CONVERGED × Δ (its converged image); the PSNR of each against the
# converged one (`focal compare`), interpolated in log(distance), gives the distance at each target,
# and the frame times (`focal bench` / vtk_compare.py medians, interpolated in log-log) the time
# there. Prints one table per workload (docs/performance.md, "VTK at equal quality").
#
#   bench/vtk/equal_quality.sh
#   WORKLOADS="chest-ct mri-head" FACTORS="4 2 1 0.5" bench/vtk/equal_quality.sh
#
# Environment: WORKLOADS (chest-ct; any of bench/vtk/workloads.sh; the MRI's 2D TF becomes 1D in
# VTK, see run.sh), SIZE (512), FACTORS ("2 1 0.5 0.25"), CONVERGED (0.125), TARGETS ("45 40"), FRAMES
# (3), THREADS (0: all cores), GRADIENTS (precomputed, as VTK), BUILD_DIR (build/bench), WORK
# (/tmp/focal-bench), FOCAL_BIN (a prebuilt focal: skips the build). VTK is installed as run.sh
# installs it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
size=${SIZE:-512}
factors=${FACTORS:-2 1 0.5 0.25}
converged=${CONVERGED:-0.125}
targets=${TARGETS:-45 40}
frames=${FRAMES:-3}
threads=${THREADS:-0}
gradients=${GRADIENTS:-precomputed}
build=${BUILD_DIR:-build/bench}
work=${WORK:-/tmp/focal-bench}
workloads=${WORKLOADS:-chest-ct}
py=/usr/bin/python3
data=$root/data
log() { printf '== %s\n' "$*" >&2; }

# shellcheck source=bench/vtk/workloads.sh
source "$root/bench/vtk/workloads.sh"
setup_peer

vtk_run() { # vtk_run DISTANCE ARGS...: vtk_compare.py on the workload at that sample distance
  local d=$1
  shift
  xvfb-run -a -s "-screen 0 1280x1024x24" "$py" bench/vtk/vtk_compare.py "$scene" "$nhdr" --json --size "$size" \
    --threads "$threads" --sample-distance "$d" "$@"
}

log "machine: $(nproc) CPUs; load before: $(uptime)"
for name in $workloads; do
  prepare "$name"
  # Δ as focal resolves it: the scene's render.slice_distance, else half the smallest spacing
  delta=$("$py" -c 'import sys; sys.path.insert(0, "bench/vtk"); import vtk_compare as v
s = v.load_jsonc(sys.argv[1]); spacing = v.read_nhdr(sys.argv[2])[2]
print(s.get("render", {}).get("slice_distance", 0) or 0.5 * min(spacing))' "$scene" "$nhdr")
  out=$work/equal-quality/$name
  mkdir -p "$out"
  rows=()
  for f in $converged $factors; do
    d=$("$py" -c "print($f * $delta)")
    for c in post preintegrated; do
      "$focal" render "$scene" --no-dof --size "$size" --slice-distance "$d" --classification "$c" \
        --set "shading.gradients=\"$gradients\"" "${set_volume[@]}" -o "$out/focal-$c-$f.png" > /dev/null
    done
    vtk_run "$d" --frames 1 --orbit 0 --png "$out/vtk-$f.png" > /dev/null
  done
  for f in $factors; do
    d=$("$py" -c "print($f * $delta)")
    log "$name: frames at $f × Δ = $d"
    for c in post preintegrated; do
      ms=$("$focal" bench "$scene" --json --size "$size" --frames "$frames" --threads "$threads" \
        --slice-distance "$d" --classification "$c" --set "shading.gradients=\"$gradients\"" "${set_volume[@]}" |
        "$py" -c 'import json, sys; print([m for m in json.load(sys.stdin)["modes"] if m["mode"] == "no_dof"][0]["median_ms"])')
      db=$("$focal" compare "$out/focal-$c-$converged.png" "$out/focal-$c-$f.png" | sed -n 's/^PSNR: *\([0-9.inf]*\).*/\1/p')
      rows+=("focal-$c $f $db $ms")
    done
    ms=$(vtk_run "$d" --frames "$frames" | "$py" -c 'import json, sys; print(json.load(sys.stdin)["median_ms"])')
    db=$("$focal" compare "$out/vtk-$converged.png" "$out/vtk-$f.png" | sed -n 's/^PSNR: *\([0-9.inf]*\).*/\1/p')
    rows+=("vtk $f $db $ms")
  done
  "$py" - "$name" "$delta" "$targets" "$converged" "${rows[@]}" << 'PY'
import math, sys
name, delta, converged = sys.argv[1], float(sys.argv[2]), sys.argv[4]
targets = [float(x) for x in sys.argv[3].split()]
runs = {}
for row in sys.argv[5:]:
    r, f, db, ms = row.split()
    runs.setdefault(r, []).append((float(f), float(db), float(ms)))
print(f"\n{name}: Δ = {delta:g}, each renderer against itself at {converged} Δ; PSNR dB / median ms per factor of Δ")
factors = sorted({f for v in runs.values() for f, _, _ in v}, reverse=True)
print(f"{'renderer':<20}" + "".join(f"{f'{f:g} Δ':>18}" for f in factors) + "".join(f"{f'at {x:g} dB':>22}" for x in targets))


def at(v, target):  # the distance and time at `target` dB: log(distance) interpolated, the time log-log
    if v[0][1] >= target:
        return f">= {v[0][0]:g} Δ, <= {v[0][2]:.0f} ms"
    for (f0, d0, m0), (f1, d1, m1) in zip(v, v[1:]):
        if d0 < target <= d1:
            f = math.exp(math.log(f0) + (target - d0) / (d1 - d0) * (math.log(f1) - math.log(f0)))
            s = (math.log(f) - math.log(f0)) / (math.log(f1) - math.log(f0))
            return f"{f:.2f} Δ, {math.exp(math.log(m0) + s * (math.log(m1) - math.log(m0))):.0f} ms"
    return "not reached"


for r, v in runs.items():
    v.sort(reverse=True)  # coarse to fine
    cells = "".join(f"{f'{db:.1f} / {ms:.0f}':>18}" for _, db, ms in v)
    print(f"{r:<20}{cells}" + "".join(f"{at(v, x):>22}" for x in targets))
PY
done
log "load after: $(uptime)"
