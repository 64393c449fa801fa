#!/bin/bash
# The images of docs/depth-of-field.md "The lens: tilt, shift and chromatic aberration":
# calibrated, paper and reference at 320², PSNR / SSIM of each slice mode against the reference.
# Usage: [KEEP_REFERENCE=1] [FOCAL_BIN=path/to/focal] scripts/figures/lens_images.sh [OUTDIR]
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../focal_bin.sh"
cd "$focal_root"
require_focal_bin
B=$FOCAL_BIN; o=${1:-docs/images}
CAM='--set camera.eye=[179.3,1000,-250] --set camera.target=[179.3,179.3,165]'
run() { # name args...
  name=$1; shift
  $B render "$@" --size 320 -q -o $o/$name-calibrated.png
  $B render "$@" --size 320 -q --dof-mode paper -o $o/$name-paper.png
  # the reference is kept when it exists and KEEP_REFERENCE=1 (it takes minutes per image)
  if [ "${KEEP_REFERENCE:-0}" != 1 ] || [ ! -f "$o/$name-reference.png" ]; then
    $B render "$@" --size 320 -q --renderer reference --lens-samples 128 -o "$o/$name-reference.png"
  fi
  echo "$name calibrated $($B compare $o/$name-calibrated.png $o/$name-reference.png | tr '\n' ' ')"
  echo "$name paper $($B compare $o/$name-paper.png $o/$name-reference.png | tr '\n' ' ')"
}
run chest-ct-miniature scenes/chest-ct.json --tilt 55,0 --shift 0,0.1 -R 0.12
run chest-ct-spine scenes/chest-ct.json $CAM --focal-plane 179.3,120,20,179.3,120,310,250,120,165
run demo-axial-ca --demo --axial-ca 0.06
run demo-lateral-ca --demo --lateral-ca 0.015
echo done
