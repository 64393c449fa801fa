#!/usr/bin/env bash
# PSNR / SSIM of the paper and calibrated depth-of-field modes against the thin-lens reference
# (docs/design.md §4-7), printed as a markdown table. See docs/depth-of-field.md.
#
# usage: scripts/figures/dof_quality_table.sh [options]
#   --size N            image size N x N (default 128)
#   --lens-samples K    reference renderer lens samples per pixel (default 128)
#   --scenes "A B"      scene names in scenes/ without .json (default "demo chest-ct mri-head")
#   --rates "R1 R2 R3"  circle-of-confusion rates (default "0.02 0.05 0.1")
#   --grids "N1 N2"     filter grids n (default "2 3 4")
#   --out DIR           keep the images in DIR (default: a temporary folder, removed at the end)
# environment: FOCAL_BIN=path/to/focal (default build/release/apps/focal/focal, scripts/focal_bin.sh)
#
# Each scene keeps its own camera, transfer function and focus point; only dof.mode, R and the
# grid change. The reference does not depend on the mode or the grid, so it is rendered once per
# (scene, R). Everything runs one render at a time.
set -euo pipefail

. "$(dirname "$0")/figure_args.sh"
size=128
lens=128
scenes="demo chest-ct mri-head"
rates="0.02 0.05 0.1"
grids="2 3 4"
out=""
figure_args 17 size=size lens-samples=lens scenes=scenes rates=rates grids=grids out=out -- "$@"
figure_out_dir

# "psnr_db" and "ssim" from `focal compare --json`, formatted for the table
metrics() {
  local json
  json=$("$FOCAL_BIN" compare "$1" "$2" --json)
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
    "$FOCAL_BIN" render "$file" -q -o "$ref" --size "$size" --dof -R "$R" \
      --renderer reference --lens-samples "$lens"
    for n in $grids; do
      row="| $scene | $R | $n"
      for mode in paper calibrated; do
        img=$out/$scene-R$R-n$n-$mode.png
        "$FOCAL_BIN" render "$file" -q -o "$img" --size "$size" --dof -R "$R" --grid "$n" \
          --dof-mode "$mode" --renderer cpu
        row="$row | $(metrics "$img" "$ref")"
      done
      echo "$row |"
    done
  done
done
