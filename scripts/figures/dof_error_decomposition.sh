#!/usr/bin/env bash
# Calibrated depth of field against the thin lens, with the error taken apart per scene and R
# (docs/depth-of-field.md, "Where the error comes from"), printed as a markdown table.
#
# usage: scripts/figures/dof_error_decomposition.sh [options]
#   --size N            image size N x N (default 128)
#   --large N           the same comparison at N x N as well (default 256; 0: skip)
#   --lens-samples K    reference lens samples per pixel (default 128)
#   --scenes "A B"      scene names in scenes/ (default "demo chest-ct mri-head")
#   --rates "R1 R2"     rates R (default "0.02 0.05 0.1")
#   --out DIR           keep the images in DIR (default: a temporary folder)
# environment: FOCAL_BIN=path/to/focal (default build/release/apps/focal/focal, scripts/focal_bin.sh)
#
# Columns, all PSNR (dB) over 8-bit sRGB (docs/design.md §7):
#   total      calibrated vs the reference (disk aperture)
#   shape      the reference with a Gaussian aperture of the disk's variance vs the disk: what a
#              blur of exactly the right variance and a Gaussian shape loses, occlusion exact
#   rest       calibrated vs the Gaussian-aperture reference: everything but the kernel shape
#              (pixel sampling, merged blurs, occlusion)
#   floor      no DOF vs the reference at R = 0.005 (CoC <= ~0.3 px): what sub-pixel lens
#              sampling alone changes (per scene)
#   large      total at the --large size: the same lens, pixels a quarter the area
set -euo pipefail

. "$(dirname "$0")/figure_args.sh"
size=128
large=256
lens=128
scenes="demo chest-ct mri-head"
rates="0.02 0.05 0.1"
out=""
figure_args 23 size=size large=large lens-samples=lens scenes=scenes rates=rates out=out -- "$@"
figure_out_dir

psnr() {
  "$FOCAL_BIN" compare "$1" "$2" --json | sed -n 's/.*"psnr_db": *\([^,}]*\).*/\1/p' | awk '{ if ($1 == "null") print "inf"; else printf "%.1f", $1 }'
}
ssim() {
  "$FOCAL_BIN" compare "$1" "$2" --json | sed -n 's/.*"ssim": *\([^,}]*\).*/\1/p' | awk '{ printf "%.4f", $1 }'
}
# render SCENE OUT SIZE ARGS...: once per output file
render() {
  local file=$1 img=$2 n=$3
  shift 3
  [[ -f "$img" ]] || "$FOCAL_BIN" render "$file" -q -o "$img" --size "$n" "$@"
}

echo "Size ${size}x${size} (large: ${large}x${large}), reference: $lens lens samples per pixel."
echo
echo "| scene | R | total | SSIM | shape | rest | floor | large |"
echo "|---|---|---|---|---|---|---|---|"
for scene in $scenes; do
  file=$root/scenes/$scene.json
  [[ -f "$file" ]] || { echo "no scene file: $file" >&2; exit 1; }
  render "$file" "$out/$scene-nodof.png" "$size" --no-dof
  render "$file" "$out/$scene-floor.png" "$size" --dof -R 0.005 --renderer reference --lens-samples "$lens"
  floor=$(psnr "$out/$scene-nodof.png" "$out/$scene-floor.png")
  for R in $rates; do
    b=$out/$scene-R$R
    render "$file" "$b-disk.png" "$size" --dof -R "$R" --renderer reference --lens-samples "$lens"
    render "$file" "$b-gauss.png" "$size" --dof -R "$R" --renderer reference --lens-samples "$lens" --aperture gaussian
    render "$file" "$b-cal.png" "$size" --dof -R "$R" --dof-mode calibrated --renderer cpu
    big="–"
    if [[ "$large" != 0 ]]; then
      render "$file" "$b-large-disk.png" "$large" --dof -R "$R" --renderer reference --lens-samples "$lens"
      render "$file" "$b-large-cal.png" "$large" --dof -R "$R" --dof-mode calibrated --renderer cpu
      big=$(psnr "$b-large-cal.png" "$b-large-disk.png")
    fi
    echo "| $scene | $R | $(psnr "$b-cal.png" "$b-disk.png") | $(ssim "$b-cal.png" "$b-disk.png") |" \
      "$(psnr "$b-gauss.png" "$b-disk.png") | $(psnr "$b-cal.png" "$b-gauss.png") | $floor | $big |"
  done
done
