#!/usr/bin/env bash
# Fails (exit 1) when a tracked C++ file (*.cpp, *.h) differs from what clang-format
# (.clang-format; Debian clang-format 14) would make of it, and names the files. Seconds, so
# scripts/test.sh runs it before the long build. Fix: clang-format -i on the files listed.
#
#   scripts/checks/check-format.sh [FILE...]     (default: every tracked *.cpp and *.h)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

format="${CLANG_FORMAT:-clang-format}"
if ! command -v "$format" > /dev/null; then
  echo "check-format: $format not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi
if [[ $# -gt 0 ]]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h')
fi
[[ ${#files[@]} -gt 0 ]] || exit 0

# one run over all files; each difference is reported as "FILE:LINE:COL: error: ..."
rc=0
report="$("$format" --dry-run -Werror --ferror-limit=1 "${files[@]}" 2>&1)" || rc=$?
mapfile -t bad < <(printf '%s\n' "$report" | sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)
if [[ $rc -ne 0 && ${#bad[@]} -eq 0 ]]; then # failed otherwise: a missing file, a bad .clang-format
  printf '%s\n' "$report" >&2
  echo "check-format: $format failed (exit $rc)" >&2
  exit 2
fi
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check-format: ${#bad[@]} file(s) not clang-formatted ($("$format" --version)):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix: clang-format -i ${bad[*]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files clang-formatted"
