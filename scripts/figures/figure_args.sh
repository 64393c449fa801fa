# Sourced by the figure scripts: the focal binary (FOCAL_BIN, scripts/focal_bin.sh), their
# one option loop and the folder their images go to.
#
#   . "$(dirname "$0")/figure_args.sh"
#   size=128 out=""                                  # defaults
#   figure_args HELP_END size=size lens-samples=lens out=out -- "$@"
#   figure_out_dir                                   # $out, or a temporary folder
#
# figure_args: `--NAME VALUE` sets the variable VAR of each NAME=VAR; -h / --help prints the
# script's comment lines 2..HELP_END; anything else is an error (exit 2).
# image_metrics A B [DIGITS] [SEPARATOR]: "PSNR SEP SSIM" of `focal compare A B` (PSNR with
# DIGITS decimals, 2; SEPARATOR " | "); scene_slice_distance SCENE: its resolved slice distance.
. "$(dirname "${BASH_SOURCE[0]}")/../focal_bin.sh"
root=$focal_root

figure_args() {
  local help_end=$1
  shift
  local -A var_of=()
  while [[ $# -gt 0 && $1 != -- ]]; do
    var_of[--${1%%=*}]=${1#*=}
    shift
  done
  [[ $# -gt 0 ]] && shift # the --
  while [[ $# -gt 0 ]]; do
    case "$1" in
      -h | --help)
        sed -n "2,${help_end}p" "$0"
        exit 0
        ;;
    esac
    if [[ -z ${var_of[$1]:-} ]]; then
      echo "$(basename "$0"): unknown option: $1" >&2
      exit 2
    fi
    if [[ $# -lt 2 ]]; then
      echo "$(basename "$0"): $1 needs a value" >&2
      exit 2
    fi
    printf -v "${var_of[$1]}" '%s' "$2"
    shift 2
  done
  require_focal_bin
}

# figure_out_dir: creates $out, or when it is empty makes a temporary folder removed at exit.
figure_out_dir() {
  if [[ -z $out ]]; then
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
  else
    mkdir -p "$out"
  fi
}

# "PSNR | SSIM" of two images (`focal compare --json`), PSNR to $3 (2) decimals, joined by $4
image_metrics() {
  local json psnr ssim
  json=$("$FOCAL_BIN" compare "$1" "$2" --json)
  psnr=$(printf '%s\n' "$json" | sed -n 's/.*"psnr_db": *\([^,}]*\).*/\1/p')
  ssim=$(printf '%s\n' "$json" | sed -n 's/.*"ssim": *\([^,}]*\).*/\1/p')
  if [[ "$psnr" =~ ^-?[0-9.]+([eE][-+]?[0-9]+)?$ ]]; then psnr=$(printf "%.${3:-2}f" "$psnr"); fi
  if [[ "$ssim" =~ ^-?[0-9.]+([eE][-+]?[0-9]+)?$ ]]; then ssim=$(printf '%.4f' "$ssim"); fi
  printf '%s%s%s' "$psnr" "${4:- | }" "$ssim"
}

# the scene's resolved slice distance (`focal info --json`: render.slice_distance 0 resolved)
scene_slice_distance() {
  "$FOCAL_BIN" info --json "$1" | sed -n 's/.*"slice_distance": *\([^,}]*\).*/\1/p' | head -n 1
}
