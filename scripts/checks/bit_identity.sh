#!/usr/bin/env bash
# Renders the bit-identity set with one focal binary into a folder of EXR files, so two
# builds can be compared byte for byte (`cmp`): CPU, GL and reference renderers; demo,
# chest CT and MRI; no DOF, paper and calibrated; tilt and chromatic aberration.
#   bash scripts/checks/bit_identity.sh BIN OUT      then   diff -r OUT_A OUT_B
set -euo pipefail
bin=${1:?usage: bit_identity.sh FOCAL_BINARY OUT_DIR}
out=${2:?usage: bit_identity.sh FOCAL_BINARY OUT_DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
size=96
render() { # name, arguments…
  local name=$1
  shift
  "$bin" render "$@" --size "$size" -o "$out/$name.exr" >/dev/null
}
for scene in demo chest-ct mri-head; do
  src=("$root/scenes/$scene.json")
  for renderer in cpu gl; do
    render "$scene-$renderer-nodof" "${src[@]}" --renderer "$renderer" --no-dof
    render "$scene-$renderer-paper" "${src[@]}" --renderer "$renderer" --dof --dof-mode paper
    render "$scene-$renderer-calibrated" "${src[@]}" --renderer "$renderer" --dof --dof-mode calibrated
    render "$scene-$renderer-tilt" "${src[@]}" --renderer "$renderer" --dof --tilt 20,-10
    render "$scene-$renderer-ca" "${src[@]}" --renderer "$renderer" --dof --axial-ca 0.05 --lateral-ca 0.01
  done
  render "$scene-reference" "${src[@]}" --renderer reference --dof --lens-samples 8
  render "$scene-reference-ca" "${src[@]}" --renderer reference --dof --lens-samples 4 --axial-ca 0.05
done
echo "rendered $(ls "$out" | wc -l) images into $out"
