#!/usr/bin/env bash
# Time to quality of the thin-lens reference (docs/design.md §6): render time and PSNR against
# a K = 256 image for fixed lens-sample counts and for adaptive sampling at several noise
# tolerances, beside the calibrated slice frame. Prints a markdown table; docs/performance.md.
#
# usage: scripts/figures/reference_time_to_quality.sh [options]
#   --scene FILE        scene file (default scenes/chest-ct.json)
#   --size N            image size N x N (default 512)
#   --fixed "K1 K2"     fixed lens-sample counts (default "4 16 64")
#   --noise "T1 T2"     adaptive tolerances, render.lens_noise (default "0.064 0.032 0.016")
#   --max K             adaptive: the most samples per pixel (default 64)
#   --out DIR           keep the images in DIR (default: a temporary folder, removed at the end)
# environment: FOCAL_BIN=path/to/focal (default build/release/apps/focal/focal, scripts/focal_bin.sh)
#
# Times are each render's own (`focal render` prints them: setup and drawing, not the volume
# load). The K = 256 truth uses seed 1, every other reference image seed 2.
set -euo pipefail

. "$(dirname "$0")/figure_args.sh"
scene=$root/scenes/chest-ct.json
size=512
fixed="4 16 64"
noise="0.064 0.032 0.016"
max=64
out=""
figure_args 16 scene=scene size=size fixed=fixed noise=noise max=max out=out -- "$@"
[[ -f $scene ]] || { echo "reference_time_to_quality: no scene file $scene" >&2; exit 1; }
figure_out_dir

# render NAME ARGS...: writes $out/NAME.png and prints "seconds samples-per-pixel"
render() {
  local name=$1
  shift
  local line
  line=$("$FOCAL_BIN" render "$scene" --size "$size" --dof "$@" -o "$out/$name.png" | grep '^wrote')
  local seconds samples
  seconds=$(sed -E 's/.*, ([0-9.]+) s\)$/\1/' <<<"$line")
  samples=$(sed -nE 's/.*, ([0-9.]+) lens samples per pixel.*/\1/p' <<<"$line")
  echo "$seconds ${samples:--}"
}
psnr() { "$FOCAL_BIN" compare "$out/$1.png" "$out/truth.png" | sed -nE 's/^PSNR: ([0-9.]+) dB.*/\1/p'; }

read -r truth_s _ < <(render truth --renderer reference --lens-samples 256 --set render.seed=1)
read -r cal_s _ < <(render calibrated --dof-mode calibrated)
echo "scene $(basename "$scene"), ${size}x${size}; K = 256 truth took ${truth_s} s"
echo
echo "| renderer | samples per pixel | time s | × calibrated | PSNR vs K = 256 |"
echo "|---|---:|---:|---:|---:|"
echo "| calibrated | | $cal_s | 1.0 | $(psnr calibrated) |"
for k in $fixed; do
  read -r s spp < <(render "fixed$k" --renderer reference --lens-samples "$k" --set render.seed=2)
  echo "| reference, K = $k | $spp | $s | $(awk -v a="$s" -v b="$cal_s" 'BEGIN{printf "%.1f", a/b}') | $(psnr "fixed$k") |"
done
for t in $noise; do
  read -r s spp < <(render "adaptive$t" --renderer reference --lens-samples "$max" --lens-noise "$t" --set render.seed=2)
  echo "| reference, adaptive, noise $t (K ≤ $max) | $spp | $s | $(awk -v a="$s" -v b="$cal_s" 'BEGIN{printf "%.1f", a/b}') | $(psnr "adaptive$t") |"
done
