#!/usr/bin/env bash
# The before/after figure pair of discontinuity meshing: daylit_office's sun patches on the
# back wall and the table's shadow, E_total on a log scale, solved with
# --discontinuity-meshing off and on, to docs/figures/sun_patches_{off,on}.png.
# Usage: bench/sharp_light_figures.sh [build dir] (default build/release).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for mode in off on; do
  "$build/apps/imrad" solve "$root/data/scenes/daylit_office.json" -o "$work/$mode" --quiet \
    --discontinuity-meshing "$mode"
  "$build/apps/imrad" render "$work/$mode" -o "$work/$mode.exr" --array E_total --log \
    --camera "pos=3,0.4,1.6:target=3,4,0.6:up=0,0,1:fov=75" --size 1200x800 --range 30,40000 \
    --false-colour "$root/docs/figures/sun_patches_$mode.png" --quiet
  echo "== docs/figures/sun_patches_$mode.png"
done
