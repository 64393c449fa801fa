#!/usr/bin/env bash
# Fails when a tracked C++ source (*.cpp) is named in no CMakeLists.txt: the build lists its
# sources one per line (no file(GLOB)), so a new file that is not added there would silently
# not be compiled. Each file is looked up in the CMakeLists.txt of every folder above it, by its
# path relative to that folder (tests/core/image_test.cpp: "core/image_test.cpp" in
# tests/CMakeLists.txt, or "image_test.cpp" in tests/core/CMakeLists.txt, ...). Also fails on
# any file(GLOB).
#
#   scripts/checks/check-cmake-sources.sh
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

# sources that are not compiled by the CMake build on purpose (built by their own scripts)
ignored='^(bench/vtk/|bench/gpu/|examples/)'

status=0
while IFS= read -r file; do
  [[ $file =~ $ignored ]] && continue
  listed=""
  dir=$(dirname "$file")
  while :; do
    rel=${file#"$dir"/}
    [[ $dir == . ]] && rel=$file
    if [[ -f $dir/CMakeLists.txt ]] &&
      grep -qE "(^|[[:space:](])${rel//./\\.}([[:space:])]|$)" "$dir/CMakeLists.txt"; then
      listed=$dir/CMakeLists.txt
      break
    fi
    [[ $dir == . ]] && break
    dir=$(dirname "$dir")
  done
  if [[ -z $listed ]]; then
    echo "check-cmake-sources: $file is listed in no CMakeLists.txt above it" >&2
    status=1
  fi
done < <(git ls-files -- '*.cpp')
if git grep -nE 'file\((GLOB|GLOB_RECURSE)' -- '*CMakeLists.txt' '*.cmake' >&2; then
  echo "check-cmake-sources: list the sources instead of file(GLOB)" >&2
  status=1
fi
[ $status -eq 0 ] && echo "check-cmake-sources: every C++ source is listed in a CMakeLists.txt"
exit $status
