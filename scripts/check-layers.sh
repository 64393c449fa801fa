#!/usr/bin/env bash
# Fails when a library header or source includes a stage above its own: the layers are
# core < volume, camera < render < io, kernels; kernels < backends; io < animation (README "Layout"). The CMake targets catch
# an upward call at link time; this catches an upward include, which may link anyway.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
declare -A allowed=(
  [core]="core"
  [volume]="core volume"
  [camera]="core camera"
  [render]="core volume camera render"
  [io]="core volume camera render io"
  [kernels]="core volume camera render kernels"
  [backends]="core volume camera render kernels backends"
  [animation]="core volume camera render io animation"
)
status=0
while IFS= read -r file; do
  layer=$(echo "$file" | cut -d/ -f3)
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
      echo "check-layers: $file includes backends/$other/ (backends share code through render/ and kernels/)" >&2
      status=1
    fi
  done < <(grep -E '^#include <focal/backends/' "$file" || true)
done < <(git ls-files 'src/focal/backends/*/*.h' 'src/focal/backends/*/*.cpp')
[ $status -eq 0 ] && echo "check-layers: every include goes down the layers"
exit $status
