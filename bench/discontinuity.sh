#!/usr/bin/env bash
# Discontinuity meshing on and off at each scene's own settings, against the path-traced
# reference on the surfaces and grids (imrad bench --convergence --factors 1): one row per
# scene and mode in docs/bench/discontinuity.csv.
# Usage: bench/discontinuity.sh [build dir] [scene ...] (default build/release, the scenes below).
# Environment: POINTS (surface points, default 1500), WORK (bench folders and their reference
# caches, default a temp folder; a folder of bench/convergence.sh's WORK reuses its references).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
shift || true
scenes=("$@")
[ ${#scenes[@]} -eq 0 ] && scenes=("$root"/data/scenes/{occluder,enclosure,office_downlights,luminous_ceiling_room,overcast_daylight_factor,daylit_office}.json)
work=${WORK:-$(mktemp -d)}
table="$root/docs/bench/discontinuity.csv"
tmp="$table.tmp"
header_written=0
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .json)
  for mode in off on; do
    out="$work/$name"
    mkdir -p "$out"
    "$build/apps/imrad" bench "$scene" -o "$out" --convergence --factors 1 \
      --surface-points "${POINTS:-1500}" --discontinuity-meshing "$mode" --quiet >/dev/null
    if [ $header_written -eq 0 ]; then
      echo "scene,discontinuity_meshing,$(head -1 "$out/convergence.csv" | cut -d, -f1-23)" >"$tmp"
      header_written=1
    fi
    echo "$name,$mode,$(sed -n 2p "$out/convergence.csv" | cut -d, -f1-23)" >>"$tmp"
    echo "== $name, discontinuity meshing $mode"
  done
done
mv "$tmp" "$table"
echo "== $table"
