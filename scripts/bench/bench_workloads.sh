#!/usr/bin/env bash
# Issue 7 workloads: `focal bench` (no DOF / paper / calibrated, CPU backend) on
#   chest-ct      scenes/chest-ct.json   (256x256x133 uint8), Phong, gradients on the fly
#   mri-head      scenes/mri-head.json   (181x217x181 uint8, 2D TF), Phong, gradients on the fly
#   chest-ct-oblique       the chest CT seen obliquely from the front, above and the side
#   chest-ct-oblique-back  ... from behind, below and the other side
#   mri-head-oblique       the MRI seen obliquely from behind, above and the right
#                 (cameras no scene uses: --set camera.eye=..., same target, distance and focus)
#   chest-ct-x2   the CT resampled x2 per axis (512x512x266) by focal_resample, same scene
#   mri-head-x2   the MRI resampled x2 per axis (362x434x362), same scene
#   rm-1024       synthetic Richtmyer-Meshkov-like 1024x1024x384 uint8 (focal_make_rm),
#                 bench/workloads/rm-1024x1024x384.json, BIG_FRAMES frames
#   rm-1024-cube  the same generator at 1024^3 (1 GiB), bench/workloads/rm-1024x1024x1024.json,
#                 camera moved back, BIG_FRAMES frames
# each at SIZE x SIZE with the slice distance of docs/design.md §3 (half the smallest spacing), under
# /usr/bin/time -v for the peak RSS; prints one table with the load time and the first frame (and keeps
# the JSON in $WORK).
#
# Generated volumes go to $WORK (default /tmp/focal-bench), /tmp/rm_1024x1024x384_uint8.raw
# (400 MB) and /tmp/rm_1024x1024x1024_uint8.raw (1 GiB): made on demand, reused when present,
# never committed.
#
# Environment: SIZE (512), FRAMES (5), BIG_FRAMES (1), THREADS (0: all), BUILD_DIR (build/bench),
# WORK (/tmp/focal-bench), ONLY (space-separated workload names), GRADIENTS (on_the_fly |
# precomputed), FOCAL_BIN (skip the build). The load average is printed before and after: on a
# shared 2-core machine a number taken under load is not comparable with one taken idle.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
size=${SIZE:-512}
frames=${FRAMES:-5}
big_frames=${BIG_FRAMES:-1}
threads=${THREADS:-0}
build=${BUILD_DIR:-build/bench}
work=${WORK:-/tmp/focal-bench}
gradients=${GRADIENTS:-on_the_fly}
only=${ONLY:-chest-ct mri-head chest-ct-oblique chest-ct-oblique-back mri-head-oblique chest-ct-x2 mri-head-x2 rm-1024 rm-1024-cube}
rm_raw=/tmp/rm_1024x1024x384_uint8.raw
rm_cube_raw=/tmp/rm_1024x1024x1024_uint8.raw
py=/usr/bin/python3 # the system python: json and nothing else needed

log() { printf '== %s\n' "$*" >&2; }

if [ -z "${FOCAL_BIN:-}" ]; then
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOCAL_BUILD_VIEWER=OFF -DFOCAL_BUILD_TESTS=OFF >&2
  fi
  cmake --build "$build" --target focal_app focal_resample focal_make_rm >&2
  FOCAL_BIN=$build/apps/focal/focal # a build without the viewer, of its own
fi
focal=$FOCAL_BIN
tools=$build/bench
mkdir -p "$work"

want() { [[ " $only " == *" $1 "* ]]; }
if want chest-ct-x2 && [ ! -f "$work/chest-ct-x2.nhdr" ]; then
  log "resampling the chest CT x2"
  "$tools/focal_resample" "$root/data/lidc2-chest-ct.nhdr" "$work/chest-ct-x2.nhdr" 2 >&2
fi
if want mri-head-x2 && [ ! -f "$work/mri-head-x2.nhdr" ]; then
  log "resampling the MRI head x2"
  "$tools/focal_resample" "$root/data/colin27-mri-head.nii.gz" "$work/mri-head-x2.nhdr" 2 >&2
fi
if want rm-1024 && [ "$(stat -c %s "$rm_raw" 2> /dev/null || echo 0)" != 402653184 ]; then
  log "generating $rm_raw (400 MB)"
  "$tools/focal_make_rm" "$rm_raw" >&2
fi
if want rm-1024-cube && [ "$(stat -c %s "$rm_cube_raw" 2> /dev/null || echo 0)" != 1073741824 ]; then
  log "generating $rm_cube_raw (1 GiB)"
  "$tools/focal_make_rm" "$rm_cube_raw" 1024 1024 1024 >&2
fi

# Oblique cameras: the scene's target, 900 mm (CT) / 540 mm (MRI) away along a diagonal, so the
# slices cut the box in hexagons and the view crosses the volume's long diagonal.
chest_oblique="--set camera.eye=[698.9,698.9,-354.6]"      # target + 519.6·(1, 1, −1); up −z
chest_oblique_back="--set camera.eye=[-340.3,-340.3,684.6]" # target + 519.6·(−1, −1, 1)
mri_oblique="--set camera.eye=[311.8,-328.8,336.8]"         # target + 311.8·(1, −1, 1); up +z

# name | scene | volume file (for `focal info`) | frames | extra options
workloads=(
  "chest-ct|scenes/chest-ct.json|$root/data/lidc2-chest-ct.nhdr|$frames|"
  "mri-head|scenes/mri-head.json|$root/data/colin27-mri-head.nii.gz|$frames|"
  "chest-ct-oblique|scenes/chest-ct.json|$root/data/lidc2-chest-ct.nhdr|$frames|$chest_oblique"
  "chest-ct-oblique-back|scenes/chest-ct.json|$root/data/lidc2-chest-ct.nhdr|$frames|$chest_oblique_back"
  "mri-head-oblique|scenes/mri-head.json|$root/data/colin27-mri-head.nii.gz|$frames|$mri_oblique"
  "chest-ct-x2|scenes/chest-ct.json|$work/chest-ct-x2.nhdr|$frames|--set volume.path=\"$work/chest-ct-x2.nhdr\""
  "mri-head-x2|scenes/mri-head.json|$work/mri-head-x2.nhdr|$frames|--set volume.path=\"$work/mri-head-x2.nhdr\""
  "rm-1024|bench/workloads/rm-1024x1024x384.json|$rm_raw|$big_frames|"
  "rm-1024-cube|bench/workloads/rm-1024x1024x1024.json|$rm_cube_raw|$big_frames|"
)

log "machine: $(nproc) CPUs, $(lscpu | sed -n 's/^Model name: *//p')"
log "load before: $(uptime)"
results=()
for w in "${workloads[@]}"; do
  IFS='|' read -r name scene volume nframes extra <<< "$w"
  want "$name" || continue
  log "$name: $focal bench $scene --size $size --frames $nframes --threads $threads --set shading.gradients=\"$gradients\" $extra"
  # shellcheck disable=SC2086 # $extra is a list of options
  /usr/bin/time -v -o "$work/$name.time" "$focal" bench "$scene" --json --size "$size" --frames "$nframes" \
    --threads "$threads" --set "shading.gradients=\"$gradients\"" $extra > "$work/$name.json"
  "$focal" info --json "$volume" > "$work/$name.info.json"
  results+=("$name")
done
log "load after: $(uptime)"

"$py" - "$work" "${results[@]}" << 'PY'
import json, re, sys
work, names = sys.argv[1], sys.argv[2:]
def find(obj, *keys):
    for k in keys:
        if isinstance(obj, dict) and k in obj: return obj[k]
    return None
print(f"{'workload':<12} {'volume':<16} {'load ms':>7} {'first ms':>8} {'slices':>6} {'no-DOF ms':>9} {'fps':>6} {'paper ms':>8} {'x':>5}"
      f" {'calib ms':>8} {'x':>5} {'Msamples/s':>10} {'RSS MiB':>8} {'vol MiB':>8} {'RSS-vol':>8} {'SIMD':>6}")
def ms(v): return f"{v:.0f}" if isinstance(v, (int, float)) else "?" # "?": a focal without the load phases
for n in names:
    b = json.load(open(f"{work}/{n}.json"))
    info = json.load(open(f"{work}/{n}.info.json"))
    dims = find(info, "dims", "size", "sizes") or find(info.get("geometry", {}), "dims")
    voxels = dims[0] * dims[1] * dims[2]
    m = {x["mode"]: x for x in b["modes"]}
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{work}/{n}.time").read()).group(1)) / 1024
    # the volume's own bytes: focal holds the voxels as stored (VoxelBuffer)
    vol = (info.get("memory_bytes") or info.get("stored_bytes") or voxels * 4) / 2**20
    nd, pa, ca = m["no_dof"], m["paper"], m["calibrated"]
    load, first = ms(b.get("load", {}).get("total_ms")), ms(b.get("first_frame_ms"))
    print(f"{n:<12} {'x'.join(map(str, dims)):<16} {load:>7} {first:>8} {nd['slices']:>6.0f} {nd['median_ms']:>9.1f} {nd['fps']:>6.2f}"
          f" {pa['median_ms']:>8.1f} {pa['ratio_to_no_dof']:>5.2f} {ca['median_ms']:>8.1f} {ca['ratio_to_no_dof']:>5.2f}"
          f" {nd['samples_per_second']/1e6:>10.1f} {rss:>8.0f} {vol:>8.0f} {rss-vol:>8.0f} {b.get('simd', '?'):>6}")
print(f"(median of the frames; load = reading the volume and its range; first = the first no-DOF frame, which builds"
      f" the renderer's derived data; x = ratio to no-DOF; samples/s = pixels x slices / no-DOF median; "
      f"RSS = peak of the whole `focal bench` process; vol = the voxels' own bytes (as stored); threads {b['threads']}, "
      f"{b['width']}x{b['height']})")
PY
