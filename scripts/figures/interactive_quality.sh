#!/usr/bin/env bash
# How close the viewer's frame while the camera moves is to the refined frame it settles on
# (docs/viewer.md, "Responsiveness"), for post-classified and pre-integrated classification,
# printed as markdown tables: PSNR / SSIM (focal compare), and frame times (focal bench).
#
# usage: scripts/figures/interactive_quality.sh [options]
#   --size N            the refined frame's size N x N (default 512, the scenes' own)
#   --scale S           resolution factor while moving (default 0.5, the viewer's default)
#   --slices F          slice distance factor while moving (default 2, the viewer's default)
#   --scenes "A B"      scene names in scenes/ without .json (default "demo chest-ct mri-head";
#                       scenes/demo.json is the built-in --demo scene)
#   --slices-preintegrated F2
#                       the last column's slice distance factor for a pre-integrated moving frame
#                       (default 4: about the post-classified moving frame's cost)
#   --frames N          focal bench frames per mode and round; 0: no timing (default 3)
#   --rounds N          interleaved timing rounds, the minimum is kept (default 2)
#   --figure FILE       also write the first scene's refined post, moving post and moving
#                       pre-integrated frames side by side (their centre halves) to FILE (.png)
#   --out DIR           keep the images in DIR (default: a temporary folder, removed at the end)
# environment: FOCAL_BIN=path/to/focal (scripts/focal_bin.sh); PYTHON (default /usr/bin/python3,
# with numpy and Pillow) runs upsample_like_viewer.py
#
# The moving frame is what render_scene(..., interactive = true) of
# apps/focal/view/render_schedule.cpp gives, rendered headlessly with each column's
# classification: size × S, the scene's slice distance (its default when 0) × F; it is
# scaled back to the refined size as the viewer's texture shows it (bilinear on the sRGB bytes,
# upsample_like_viewer.py) and compared with the refined frame of the classification named in
# each column. Each scene keeps its camera, TF and DOF. Everything runs one render at a time.
set -euo pipefail

. "$(dirname "$0")/figure_args.sh"
size=512
scale=0.5
slices=2
slices_pre=4
scenes="demo chest-ct mri-head"
frames=3
rounds=2
figure=""
out=""
figure_args 28 size=size scale=scale slices=slices slices-preintegrated=slices_pre scenes=scenes frames=frames rounds=rounds figure=figure out=out -- "$@"
figure_out_dir
PYTHON=${PYTHON:-/usr/bin/python3}
small=$(awk -v n="$size" -v s="$scale" 'BEGIN { v = int(n * s + 0.5); print (v < 1 ? 1 : v) }')

# "PSNR / SSIM" of two images
metrics() { image_metrics "$1" "$2" 1 " / "; }


# the minimum over the bench's min_ms of a mode ("none" or the scene's "calibrated")
bench_ms() {
  local mode=$1
  shift
  "$FOCAL_BIN" bench "$@" --json --frames "$frames" --threads 0 |
    tr -d '\n ' | grep -o "\"min_ms\":[0-9.eE+-]*,\"mode\":\"$mode\"" |
    sed 's/"min_ms":\([^,]*\),.*/\1/' | awk '{ printf "%.1f", $1 }'
}

declare -a time_rows=()
echo "Refined: ${size}², the scene's slice distance Δ. Moving: ${small}² at $slices Δ, scaled to ${size}²"
echo "as the viewer shows it. PSNR dB / SSIM against the refined frame of each column's classification."
echo
echo "| scene | moving post vs refined post | moving pre-integrated vs refined post" \
  "| moving pre-integrated vs refined pre-integrated | refined pre-integrated vs refined post" \
  "| moving post at Δ vs refined post | moving pre-integrated at $slices_pre Δ vs refined post |"
echo "|---|---|---|---|---|---|---|"
for scene in $scenes; do
  input=$root/scenes/$scene.json
  [[ -f "$input" ]] || { echo "no scene file: $input" >&2; exit 1; }
  delta=$(scene_slice_distance "$input")
  coarse=$(awk -v d="$delta" -v f="$slices" 'BEGIN { printf "%.9g", d * f }')
  coarser=$(awk -v d="$delta" -v f="$slices_pre" 'BEGIN { printf "%.9g", d * f }')
  for c in post preintegrated; do
    "$FOCAL_BIN" render "$input" -q -o "$out/$scene-refined-$c.png" --size "$size" --classification "$c"
    "$FOCAL_BIN" render "$input" -q -o "$out/$scene-moving-$c-small.png" --size "$small" \
      --slice-distance "$coarse" --classification "$c"
    "$PYTHON" "$root/scripts/figures/upsample_like_viewer.py" "$out/$scene-moving-$c-small.png" \
      "$out/$scene-moving-$c.png" "$size" "$size"
  done
  # the resolution alone: the moving size at the refined slice distance
  "$FOCAL_BIN" render "$input" -q -o "$out/$scene-moving-post-delta-small.png" --size "$small" \
    --slice-distance "$delta" --classification post
  "$PYTHON" "$root/scripts/figures/upsample_like_viewer.py" "$out/$scene-moving-post-delta-small.png" \
    "$out/$scene-moving-post-delta.png" "$size" "$size"
  # pre-integrated at the coarser slices
  "$FOCAL_BIN" render "$input" -q -o "$out/$scene-moving-preintegrated-coarser-small.png" --size "$small" \
    --slice-distance "$coarser" --classification preintegrated
  "$PYTHON" "$root/scripts/figures/upsample_like_viewer.py" "$out/$scene-moving-preintegrated-coarser-small.png" \
    "$out/$scene-moving-preintegrated-coarser.png" "$size" "$size"
  echo "| $scene | $(metrics "$out/$scene-moving-post.png" "$out/$scene-refined-post.png")" \
    "| $(metrics "$out/$scene-moving-preintegrated.png" "$out/$scene-refined-post.png")" \
    "| $(metrics "$out/$scene-moving-preintegrated.png" "$out/$scene-refined-preintegrated.png")" \
    "| $(metrics "$out/$scene-refined-preintegrated.png" "$out/$scene-refined-post.png")" \
    "| $(metrics "$out/$scene-moving-post-delta.png" "$out/$scene-refined-post.png")" \
    "| $(metrics "$out/$scene-moving-preintegrated-coarser.png" "$out/$scene-refined-post.png") |"
  if [[ $frames != 0 ]]; then
    declare -A best=()
    for ((r = 0; r < rounds; r++)); do
      for key in refined-post refined-preintegrated moving-post moving-preintegrated moving-preintegrated-coarser; do
        case $key in
          refined-*) args=(--size "$size" --slice-distance "$delta") ;;
          *-coarser) args=(--size "$small" --slice-distance "$coarser") ;;
          *) args=(--size "$small" --slice-distance "$coarse") ;;
        esac
        c=post
        [[ $key == *preintegrated* ]] && c=preintegrated
        ms=$(bench_ms calibrated "$input" "${args[@]}" --classification "$c")
        if [[ -z ${best[$key]:-} ]] || awk -v a="$ms" -v b="${best[$key]}" 'BEGIN { exit !(a < b) }'; then
          best[$key]=$ms
        fi
      done
    done
    time_rows+=("| $scene | ${best[refined-post]} | ${best[refined-preintegrated]} | ${best[moving-post]} | ${best[moving-preintegrated]} | ${best[moving-preintegrated-coarser]} |")
    unset best
  fi
done
if [[ $frames != 0 ]]; then
  echo
  echo "Frame times, ms (focal bench --frames $frames --threads 0, the scene's DOF; minimum over $rounds"
  echo "interleaved rounds):"
  echo
  echo "| scene | refined post | refined pre-integrated | moving post | moving pre-integrated" \
    "| moving pre-integrated at $slices_pre Δ |"
  echo "|---|---|---|---|---|---|"
  printf '%s\n' "${time_rows[@]}"
fi
if [[ -n $figure ]]; then
  first=${scenes%% *}
  "$PYTHON" - "$figure" "$out/$first-refined-post.png" "$out/$first-moving-post.png" \
    "$out/$first-moving-preintegrated.png" <<'PY'
import sys
from PIL import Image
ims = [Image.open(p).convert("RGB") for p in sys.argv[2:]]
w, h = ims[0].size
strip = Image.new("RGB", (3 * (w // 2) + 8, h // 2), (255, 255, 255))
for i, im in enumerate(ims):
    strip.paste(im.crop((w // 4, h // 4, w // 4 + w // 2, h // 4 + h // 2)), (i * (w // 2 + 4), 0))
strip.save(sys.argv[1])
PY
fi
