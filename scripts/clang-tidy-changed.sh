#!/usr/bin/env bash
# clang-tidy (.clang-tidy's checks) on the .cpp files a change touches relative to BASE.
#
#   scripts/clang-tidy-changed.sh [BASE]
#
# BASE: a commit, branch or tag; default origin/main, else main. "Touches": added, copied,
# modified or renamed between the merge base of BASE and HEAD and the working tree (so
# uncommitted edits count), plus untracked .cpp files. Only files in the compile database
# (build/release/compile_commands.json, from `cmake --preset release`; FOCAL_TIDY_BUILD_DIR
# picks another build folder) can be checked; the others are listed and skipped.
#
# Findings are reported for those .cpp files and for the headers the change touches, not for
# the rest of the headers they include. Exit status: 0 no findings, 1 findings (or a file
# clang-tidy could not parse), 2 usage or setup error.
# FOCAL_TIDY_JOBS: files checked at once (default 1: the build machines are shared).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${FOCAL_TIDY_BUILD_DIR:-build/release}"
jobs="${FOCAL_TIDY_JOBS:-1}"
tidy="${CLANG_TIDY:-clang-tidy}"

if [[ $# -gt 1 || "${1:-}" == -h || "${1:-}" == --help ]]; then
  sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 2
fi
if [[ $# -eq 1 ]]; then
  base="$1"
elif git rev-parse --verify --quiet origin/main > /dev/null; then
  base=origin/main
else
  base=main
fi
if ! git rev-parse --verify --quiet "$base^{commit}" > /dev/null; then
  echo "clang-tidy-changed: no commit named '$base'" >&2
  exit 2
fi
if ! command -v "$tidy" > /dev/null; then
  echo "clang-tidy-changed: $tidy not found (Debian: apt-get install clang-tidy)" >&2
  exit 2
fi
if [[ ! -f "$build_dir/compile_commands.json" ]]; then
  echo "clang-tidy-changed: no $build_dir/compile_commands.json: run 'cmake --preset release' first" >&2
  exit 2
fi

merge_base="$(git merge-base "$base" HEAD)"
mapfile -t changed < <({
  git diff --name-only --diff-filter=ACMR "$merge_base" --
  git ls-files --others --exclude-standard
} | sort -u)

sources=()
headers=()
for f in "${changed[@]}"; do
  [[ -f "$f" ]] || continue
  case "$f" in
  *.cpp) sources+=("$f") ;;
  *.h) headers+=("$f") ;;
  esac
done
if [[ ${#sources[@]} -eq 0 ]]; then
  echo "clang-tidy-changed: no .cpp file changed relative to $base ($(git rev-parse --short "$merge_base"))"
  exit 0
fi

# the files the compile database knows, as absolute paths
root="$(pwd -P)"
mapfile -t known < <(python3 -c '
import json, os, sys
for entry in json.load(open(sys.argv[1])):
    print(os.path.realpath(os.path.join(entry.get("directory", ""), entry["file"])))
' "$build_dir/compile_commands.json" | sort -u)
declare -A in_db=()
for k in "${known[@]}"; do in_db["$k"]=1; done

checked=()
for f in "${sources[@]}"; do
  if [[ -n "${in_db["$root/$f"]:-}" ]]; then
    checked+=("$f")
  else
    echo "clang-tidy-changed: skipping $f (not in $build_dir/compile_commands.json)"
  fi
done
if [[ ${#checked[@]} -eq 0 ]]; then
  echo "clang-tidy-changed: none of the changed .cpp files is in the compile database"
  exit 0
fi

# findings in the changed headers are reported too; other headers stay quiet
header_filter='^$'
if [[ ${#headers[@]} -gt 0 ]]; then
  header_filter="$(printf '%s\n' "${headers[@]}" | sed 's/[].[^$*+?(){}|\\]/\\&/g' | paste -sd '|')"
  header_filter="^$(printf '%s' "$root" | sed 's/[].[^$*+?(){}|\\]/\\&/g')/($header_filter)\$"
fi

echo "clang-tidy-changed: ${#checked[@]} file(s) changed relative to $base ($(git rev-parse --short "$merge_base")):"
printf '  %s\n' "${checked[@]}"

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
# -p: the compile database; --quiet: no "N warnings generated" lines
printf '%s\n' "${checked[@]}" |
  xargs -P "$jobs" -I{} nice -n 10 "$tidy" --quiet -p "$build_dir" --header-filter="$header_filter" {} \
    > "$log" 2> >(grep -v -e '^[0-9]* warnings\? generated\.$' -e '^Suppressed [0-9]* warnings' \
      -e '^Use -header-filter=' -e '^Error while processing' >&2) || true
cat "$log"

# a finding: "path:line:col: warning|error: ..." in a checked file or a changed header
# (a header's finding counts once, however many of the files include it)
findings="$(grep -E '^[^ :]+:[0-9]+:[0-9]+: (warning|error):' "$log" | sort -u || true)"
count=0
if [[ -n "$findings" ]]; then count="$(printf '%s\n' "$findings" | wc -l)"; fi
if [[ "$count" -gt 0 ]]; then
  echo "clang-tidy-changed: $count finding(s) in the changed files" >&2
  exit 1
fi
echo "clang-tidy-changed: no findings"
