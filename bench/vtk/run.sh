#!/usr/bin/env bash
# Peer comparison in one run: `focal bench` (its no_dof row is the number that compares) against
# VTK (bench/vtk/vtk_compare.py) on the same volume, image size, sample distance, TF, shading
# and camera, per backend: focal's CPU backend against VTK's CPU ray caster
# (vtkFixedPointVolumeRayCastMapper), focal's `--renderer gl` against VTK's GPU ray caster
# (vtkOpenGLGPUVolumeRayCastMapper) on the same GL (without a GPU: Mesa llvmpipe under xvfb
# for VTK, EGL surfaceless llvmpipe for focal). Each round runs focal, VTK of every backend in
# turn (ROUNDS rounds), so load from other users hits all alike. Prints per round and backend
# both median frame times and the ratio VTK / focal no-DOF.
#
# VTK is not in scripts/setup/debian-packages.txt (python3-vtk9 pulls in ~400 MB): if
# `/usr/bin/python3 -c "import vtk"` fails this script installs python3-vtk9 (and xvfb,
# xauth for an X server; Debian's VTK renders through GLX) with apt-get, and says so.
#
# Environment: WORKLOADS ("chest-ct mri-head"; also chest-ct-oblique (bench/vtk/chest-ct-oblique.json),
# chest-ct-x2 mri-head-x2 rm-1024, made as in scripts/bench/bench_workloads.sh), BACKENDS ("cpu gl"), SIZE (512), FRAMES (5), ROUNDS (2), THREADS (0: all cores, for
# both), GRADIENTS (precomputed: like VTK, which always precomputes normals; on_the_fly),
# BUILD_DIR (build/bench), WORK (/tmp/focal-bench), FOCAL_BIN (a prebuilt focal: skips the build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
size=${SIZE:-512}
frames=${FRAMES:-5}
rounds=${ROUNDS:-2}
threads=${THREADS:-0}
gradients=${GRADIENTS:-precomputed}
build=${BUILD_DIR:-build/bench}
work=${WORK:-/tmp/focal-bench}
workloads=${WORKLOADS:-chest-ct mri-head}
backends=${BACKENDS:-cpu gl}
py=/usr/bin/python3
log() { printf '== %s\n' "$*" >&2; }

data=$root/data
# shellcheck source=bench/vtk/workloads.sh
source "$root/bench/vtk/workloads.sh"
setup_peer

log "machine: $(nproc) CPUs, $(lscpu | sed -n 's/^Model name: *//p'); load before: $(uptime)"
summary=()
for name in $workloads; do
  prepare "$name"
  for r in $(seq 1 "$rounds"); do
    for b in $backends; do
      mapper=$([ "$b" = gl ] && echo gpu || echo cpu)
      log "$name round $r: focal bench --renderer $b"
      "$focal" bench "$scene" --json --renderer "$b" --size "$size" --frames "$frames" --threads "$threads" \
        --set "shading.gradients=\"$gradients\"" "${set_volume[@]}" > "$work/$name.focal-$b.$r.json"
      log "$name round $r: VTK $mapper mapper"
      xvfb-run -a -s "-screen 0 1280x1024x24" "$py" bench/vtk/vtk_compare.py "$scene" "$nhdr" --json --size "$size" \
        --frames "$frames" --threads "$threads" --mapper "$mapper" > "$work/$name.vtk-$b.$r.json"
      summary+=("$name $r $b")
    done
  done
done
log "load after: $(uptime)"

"$py" - "$work" "${summary[@]}" << 'PY'
import json, sys
work = sys.argv[1]
print(f"{'workload':<16} {'round':>5} {'focal':>5} {'no-DOF ms':>9} {'paper ms':>9} {'calib ms':>9} {'VTK mapper':>32}"
      f" {'VTK ms':>9} {'VTK/focal':>9} {'threads':>7}")
notes = set()
for entry in sys.argv[2:]:
    name, r, b = entry.split()
    f = json.load(open(f"{work}/{name}.focal-{b}.{r}.json"))
    v = json.load(open(f"{work}/{name}.vtk-{b}.{r}.json"))
    m = {x["mode"]: x for x in f["modes"]}
    nd = m["no_dof"]["median_ms"]
    print(f"{name:<16} {r:>5} {b:>5} {nd:>9.1f} {m['paper']['median_ms']:>9.1f} {m['calibrated']['median_ms']:>9.1f}"
          f" {v['peer']:>32} {v['median_ms']:>9.1f} {v['median_ms'] / nd:>8.2f}x {f['threads']:>3}/{v['threads']:<3}")
    notes.update(v["notes"])
    notes.update(f"VTK GL: {g.strip()}" for g in v.get("gl", []))
for n in sorted(notes):
    print("note (VTK side):", n)
print("median frame times, camera orbiting 0.5 deg per frame; VTK/focal > 1: focal faster")
PY
