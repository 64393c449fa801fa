# Sourced by bench/vtk/run.sh and bench/vtk/equal_quality.sh. Needs $py, $build, $work, $data
# and log().
#
# setup_peer: installs python3-vtk9, xvfb and xauth with apt-get when `import vtk` or xvfb-run is
# missing, configures $build when it has no build files, and sets `focal` to $FOCAL_BIN or to the
# focal built there (with the bench tools); makes $work.
setup_peer() {
  if ! "$py" -c "import vtk" 2> /dev/null || ! command -v xvfb-run > /dev/null; then
    log "python3-vtk9 / xvfb missing: installing them with apt-get (not in scripts/setup/debian-packages.txt: large)"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >&2
    apt-get install -y -qq --no-install-recommends python3-vtk9 xvfb xauth >&2
  fi
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOCAL_BUILD_VIEWER=OFF -DFOCAL_BUILD_TESTS=OFF >&2
  fi
  if [ -z "${FOCAL_BIN:-}" ]; then
    cmake --build "$build" --target focal_app focal_resample focal_make_rm >&2
    focal=$build/apps/focal/focal
  else # a pinned binary (the tools must already be built in $build/bench)
    focal=$FOCAL_BIN
  fi
  mkdir -p "$work"
}

# prepare NAME sets `scene`, `nhdr` (the raw NRRD VTK reads) and `set_volume` (focal's --set for
# the same file; FACTOR 1: focal_resample writes the raw NRRD, 0: a generated RM volume).
prepare() {
  case $1 in
  chest-ct) scene=scenes/chest-ct.json src=$data/lidc2-chest-ct.nhdr factor=1 ;;
  chest-ct-oblique) scene=bench/vtk/chest-ct-oblique.json src=$data/lidc2-chest-ct.nhdr factor=1 ;;
  mri-head) scene=scenes/mri-head.json src=$data/colin27-mri-head.nii.gz factor=1 ;;
  chest-ct-x2) scene=scenes/chest-ct.json src=$data/lidc2-chest-ct.nhdr factor=2 ;;
  mri-head-x2) scene=scenes/mri-head.json src=$data/colin27-mri-head.nii.gz factor=2 ;;
  rm-1024) scene=bench/workloads/rm-1024x1024x384.json src=/tmp/rm_1024x1024x384_uint8.raw factor=0 depth=384 ;;
  rm-1024-cube) scene=bench/workloads/rm-1024x1024x1024.json src=/tmp/rm_1024x1024x1024_uint8.raw factor=0 depth=1024 ;;
  *) log "unknown workload $1"; exit 2 ;;
  esac
  nhdr=$work/${1%-oblique}.vtk.nhdr
  if [ "$factor" = 0 ]; then # a raw RM volume: generate it, describe it for VTK
    [ "$(stat -c %s "$src" 2> /dev/null || echo 0)" = $((1024 * 1024 * depth)) ] ||
      "$build/bench/focal_make_rm" "$src" 1024 1024 "$depth" >&2
    printf 'NRRD0004\ntype: uint8\ndimension: 3\nspace dimension: 3\nsizes: 1024 1024 %s\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (0,0,0)\nencoding: raw\ndata file: %s\n' "$depth" "$src" > "$nhdr"
    set_volume=()
  else
    [ -f "$nhdr" ] || "$build/bench/focal_resample" "$src" "$nhdr" "$factor" >&2
    # focal reads the same uncompressed file VTK reads
    set_volume=(--set "volume.path=\"$nhdr\"")
  fi
}

