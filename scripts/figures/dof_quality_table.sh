#!/usr/bin/env bash
# PSNR / SSIM of the paper and calibrated depth-of-field modes against the thin-lens reference
# (docs/design.md §4-7), printed as a markdown table; calibrated (post-classified and
# pre-integrated) also against a converged reference: the thin lens at a finer slice distance.
# See docs/depth-of-field.md.
#
# usage: scripts/figures/dof_quality_table.sh [options]
#   --size N            image size N x N (default 128)
#   --lens-samples K    reference renderer lens samples per pixel (default 128)
#   --scenes "A B"      scene names in scenes/ without .json (default "demo chest-ct mri-head")
#   --rates "R1 R2 R3"  circle-of-confusion rates (default "0.02 0.05 0.1")
#   --grids "N1 N2"     filter grids n (default "2 3 4")
#   --converged F       the converged reference's slice distance is the scene's default / F
#                       (default 8; 0: no converged columns)
#   --out DIR           keep the images in DIR (default: a temporary folder, removed at the end)
# environment: FOCAL_BIN=path/to/focal (default build/release/apps/focal/focal, scripts/focal_bin.sh)
#
# Each scene keeps its own camera, transfer function and focus point; only dof.mode, R and the
# grid change. The reference does not depend on the mode or the grid, so it is rendered once per
# (scene, R), and so is the converged one; calibrated does not depend on the grid either, so its
# converged columns are rendered once per (scene, R) as well. Everything runs one render at a time.
set -euo pipefail

. "$(dirname "$0")/figure_args.sh"
size=128
lens=128
scenes="demo chest-ct mri-head"
rates="0.02 0.05 0.1"
grids="2 3 4"
converged=8
out=""
figure_args 21 size=size lens-samples=lens scenes=scenes rates=rates grids=grids converged=converged out=out -- "$@"
figure_out_dir

# "psnr_db" and "ssim" from `focal compare --json`, formatted for the table
metrics() { image_metrics "$1" "$2"; }


if [[ $converged == 0 ]]; then
  echo "Size ${size}x${size}, reference: thin-lens Monte Carlo with $lens lens samples per pixel."
  echo
  echo "| scene | R | n | paper PSNR (dB) | paper SSIM | calibrated PSNR (dB) | calibrated SSIM |"
  echo "|---|---|---|---|---|---|---|"
else
  echo "Size ${size}x${size}, reference: thin-lens Monte Carlo with $lens lens samples per pixel, at the"
  echo "scene's default slice distance Δ; converged: the same at Δ/$converged (PSNR dB / SSIM)."
  echo
  echo "| scene | R | n | paper PSNR (dB) | paper SSIM | calibrated PSNR (dB) | calibrated SSIM" \
    "| calibrated vs converged | calibrated pre-integrated vs converged |"
  echo "|---|---|---|---|---|---|---|---|---|"
fi
declare -a ref_rows=()
for scene in $scenes; do
  file=$root/scenes/$scene.json
  [[ -f "$file" ]] || { echo "no scene file: $file" >&2; exit 1; }
  if [[ $converged != 0 ]]; then
    delta=$(scene_slice_distance "$file")
    fine=$(awk -v d="$delta" -v f="$converged" 'BEGIN { printf "%.9g", d / f }')
  fi
  for R in $rates; do
    ref=$out/$scene-R$R-reference-K$lens.png
    "$FOCAL_BIN" render "$file" -q -o "$ref" --size "$size" --dof -R "$R" \
      --renderer reference --lens-samples "$lens"
    conv_cells=""
    if [[ $converged != 0 ]]; then
      conv=$out/$scene-R$R-reference-K$lens-converged.png
      "$FOCAL_BIN" render "$file" -q -o "$conv" --size "$size" --dof -R "$R" \
        --renderer reference --lens-samples "$lens" --slice-distance "$fine"
      ref_rows+=("| $scene | $R | $(metrics "$ref" "$conv" | sed 's/ | / \/ /') |")
      for classification in post preintegrated; do
        img=$out/$scene-R$R-calibrated-$classification.png
        "$FOCAL_BIN" render "$file" -q -o "$img" --size "$size" --dof -R "$R" \
          --dof-mode calibrated --classification "$classification" --renderer cpu
        conv_cells="$conv_cells | $(metrics "$img" "$conv" | sed 's/ | / \/ /')"
      done
    fi
    for n in $grids; do
      row="| $scene | $R | $n"
      for mode in paper calibrated; do
        img=$out/$scene-R$R-n$n-$mode.png
        "$FOCAL_BIN" render "$file" -q -o "$img" --size "$size" --dof -R "$R" --grid "$n" \
          --dof-mode "$mode" --renderer cpu
        row="$row | $(metrics "$img" "$ref")"
      done
      echo "$row$conv_cells |"
    done
  done
done
if [[ $converged != 0 ]]; then
  echo
  echo "The reference at Δ against the converged one (PSNR dB / SSIM):"
  echo
  echo "| scene | R | reference at Δ vs converged |"
  echo "|---|---|---|"
  printf '%s\n' "${ref_rows[@]}"
fi
