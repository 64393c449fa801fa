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
