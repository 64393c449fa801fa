#!/usr/bin/env bash
# The occlusion figures of docs/depth-of-field.md "Occlusion shading with depth of field": the
# slice renderer against the Monte Carlo reference on the demo, occlusion off and on, without
# and with DOF (the reference with DOF and occlusion takes minutes), both gathers (disk, rays),
# the reference's noise (two seeds), the error by cone angle, and R = 0 against no DOF; then
# the doc's images.
#   scripts/figures/occlusion_table.sh [SIZE] [OUT_DIR]       (SIZE 128, OUT_DIR a temporary folder)
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../focal_bin.sh"
require_focal_bin
size=${1:-128}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
on='shading.occlusion="directional"'
render() { "$FOCAL_BIN" render -q "$@"; }
psnr() { "$FOCAL_BIN" compare "$1" "$2" | head -1; }
for dof in no-dof dof; do
  for occlusion in none directional; do
    set_occlusion="shading.occlusion=\"$occlusion\""
    render --demo --size "$size" --"$dof" --set "$set_occlusion" -o "$out/cpu-$dof-$occlusion.png"
    render --demo --size "$size" --"$dof" --set "$set_occlusion" --renderer reference -o "$out/ref-$dof-$occlusion.png"
    echo "$dof, occlusion $occlusion, slices vs reference: $(psnr "$out/cpu-$dof-$occlusion.png" "$out/ref-$dof-$occlusion.png")"
  done
done
render --demo --size "$size" --no-dof --set "$on" --set render.seed=2 --renderer reference -o "$out/ref-seed2.png"
echo "reference noise (seed 1 vs 2): $(psnr "$out/ref-no-dof-directional.png" "$out/ref-seed2.png")"
for dof in no-dof dof; do
  render --demo --size "$size" --"$dof" --set "$on" --occlusion-gather rays -o "$out/cpu-$dof-rays.png"
  echo "$dof, occlusion directional, rays gather, slices vs reference: $(psnr "$out/cpu-$dof-rays.png" "$out/ref-$dof-directional.png")"
done
for angle in 5 20 45 70; do
  a="shading.occlusion_angle=$angle"
  render --demo --size "$size" --no-dof --set "$on" --set "$a" -o "$out/cpu-angle.png"
  render --demo --size "$size" --no-dof --set "$on" --set "$a" --occlusion-gather rays -o "$out/cpu-angle-rays.png"
  render --demo --size "$size" --no-dof --set "$on" --set "$a" --renderer reference -o "$out/ref-angle.png"
  echo "angle $angle: $(psnr "$out/cpu-angle.png" "$out/ref-angle.png"), rays $(psnr "$out/cpu-angle-rays.png" "$out/ref-angle.png") (without occlusion: $(psnr "$out/cpu-no-dof-none.png" "$out/ref-angle.png"))"
done
for mode in paper calibrated; do
  render --demo --size "$size" --dof --dof-mode "$mode" -R 0 --set "$on" -o "$out/r0-$mode.png"
  echo "R = 0, $mode, vs no DOF: $(psnr "$out/r0-$mode.png" "$out/cpu-no-dof-directional.png")"
done
images="$focal_root/docs/images"
for scene in chest-ct mri-head; do
  for dof in nodof dof; do
    flag=$([ "$dof" = dof ] && echo --dof || echo --no-dof)
    render "$focal_root/scenes/$scene.json" --size 256 "$flag" -o "$images/$scene-occlusion-off-$dof.png"
    render "$focal_root/scenes/$scene.json" --size 256 "$flag" --set "$on" -o "$images/$scene-occlusion-on-$dof.png"
  done
done
