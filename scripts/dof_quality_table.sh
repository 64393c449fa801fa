#!/usr/bin/env bash
# PSNR / SSIM of the paper and calibrated depth-of-field modes against the thin-lens reference
# (docs/design.md §4-7), printed as a markdown table. See docs/depth-of-field.md.
#
# usage: scripts/dof_quality_table.sh [options]
#   --size N            image size N x N (default 128)
#   --lens-samples K    reference renderer lens samples per pixel (default 128)
#   --scenes "A B"      scene names in scenes/ without .json (default "demo chest-ct mri-head")
#   --rates "R1 R2 R3"  circle-of-confusion rates (default "0.02 0.05 0.1")
#   --grids "N1 N2"     filter grids n (default "2 3 4")
#   --out DIR           keep the images in DIR (default: a temporary folder, removed at the end)
# environment: FOCAL=path/to/focal (default build/release/apps/focal/focal)
#
# Each scene keeps its own camera, transfer function and focus point; only dof.mode, R and the
# grid change. The reference does not depend on the mode or the grid, so it is rendered once per
# (scene, R). Everything runs one render at a time.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
focal=${FOCAL:-$root/build/release/apps/focal/focal}
size=128
lens=128
scenes="demo chest-ct mri-head"
rates="0.02 0.05 0.1"
grids="2 3 4"
out=""

while [[ $# -gt 0 ]]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --lens-samples) lens=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --rates) rates=$2; shift 2 ;;
    --grids) grids=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done

[[ -x "$focal" ]] || { echo "focal binary not found: $focal (build first, or set FOCAL)" >&2; exit 1; }
if [[ -z "$out" ]]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
else
  mkdir -p "$out"
fi

# "psnr_db" and "ssim" from `focal compare --json`, formatted for the table
metrics() {
  local json
  json=$("$focal" compare "$1" "$2" --json)
  local psnr ssim
  psnr=$(printf '%s\n' "$json" | sed -n 's/.*"psnr_db": *\([^,}]*\).*/\1/p')
  ssim=$(printf '%s\n' "$json" | sed -n 's/.*"ssim": *\([^,}]*\).*/\1/p')
  if [[ "$psnr" =~ ^-?[0-9.]+([eE][-+]?[0-9]+)?$ ]]; then psnr=$(printf '%.2f' "$psnr"); fi
  if [[ "$ssim" =~ ^-?[0-9.]+([eE][-+]?[0-9]+)?$ ]]; then ssim=$(printf '%.4f' "$ssim"); fi
  printf '%s | %s' "$psnr" "$ssim"
}

echo "Size ${size}x${size}, reference: thin-lens Monte Carlo with $lens lens samples per pixel."
echo
echo "| scene | R | n | paper PSNR (dB) | paper SSIM | calibrated PSNR (dB) | calibrated SSIM |"
echo "|---|---|---|---|---|---|---|"
for scene in $scenes; do
  file=$root/scenes/$scene.json
  [[ -f "$file" ]] || { echo "no scene file: $file" >&2; exit 1; }
  for R in $rates; do
    ref=$out/$scene-R$R-reference-K$lens.png
    "$focal" render "$file" -q -o "$ref" --size "$size" --dof -R "$R" \
      --renderer reference --lens-samples "$lens"
    for n in $grids; do
      row="| $scene | $R | $n"
      for mode in paper calibrated; do
        img=$out/$scene-R$R-n$n-$mode.png
        "$focal" render "$file" -q -o "$img" --size "$size" --dof -R "$R" --grid "$n" \
          --dof-mode "$mode" --renderer cpu
        row="$row | $(metrics "$img" "$ref")"
      done
      echo "$row |"
    done
  done
done
