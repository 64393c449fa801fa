#!/usr/bin/env bash
# Fails when a library header or source includes a stage above its own: the layers are
# core < volume, camera < scene < frame < kernels < backends; io's scene files (scene_file,
# scene_volume, json_scene_*) sit above scene, its volume and image readers above volume only; io, frame <
# animation (README "Layout"). The CMake targets catch an upward call at link time; this
# catches an upward include, which may link anyway.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
declare -A allowed=(
  [core]="core"
  [volume]="core volume"
  [camera]="core camera"
  [scene]="core volume camera scene"
  [frame]="core volume camera scene frame"
  [io]="core volume io"
  [io_scene]="core volume camera scene io"
  [kernels]="core volume camera scene frame kernels"
  [backends]="core volume camera scene frame kernels backends"
  [animation]="core volume camera scene frame io animation"
)
status=0
while IFS= read -r file; do
  layer=$(echo "$file" | cut -d/ -f3)
  case "$file" in src/focal/io/scene_file.* | src/focal/io/scene_volume.* | src/focal/io/json_scene_*) layer=io_scene ;; esac
  [ -n "${allowed[$layer]:-}" ] || continue
  while IFS= read -r line; do
    target=$(echo "$line" | sed -E 's|.*#include <focal/([a-z_]+)/.*|\1|')
    if [[ " ${allowed[$layer]} " != *" $target "* ]]; then
      echo "check-layers: $file includes focal/$target/ (a $layer file may include: ${allowed[$layer]})" >&2
      status=1
    fi
  done < <(grep -E '^#include <focal/' "$file" || true)
done < <(git ls-files 'src/focal/*.h' 'src/focal/*.cpp')
# no backend includes another backend's headers
while IFS= read -r file; do
  own=$(echo "$file" | cut -d/ -f4)
  while IFS= read -r line; do
    other=$(echo "$line" | sed -E 's|.*#include <focal/backends/([a-z_]+)/.*|\1|')
    if [ "$other" != "$own" ] && [ "$(basename "$file")" != make_renderer.cpp ]; then
      echo "check-layers: $file includes backends/$other/ (backends share code through frame/ and kernels/)" >&2
      status=1
    fi
  done < <(grep -E '^#include <focal/backends/' "$file" || true)
done < <(git ls-files 'src/focal/backends/*/*.h' 'src/focal/backends/*/*.cpp')
[ $status -eq 0 ] && echo "check-layers: every include goes down the layers"
exit $status
