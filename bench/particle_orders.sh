#!/usr/bin/env bash
# The order of convergence of chapter 11's integrators against the true motion (the tests of
# tests/particles/chapter11.cmake, in one call, for the numerics page): half an orbit of a point mass
# at h, h/2 and h/4, with and without linear drag.
#   bench/particle_orders.sh BIN_DIR TOOLS_DIR PARTICLE_SCENES OUTDIR
set -euo pipefail
bin=${1:?folder of the programs} tools=${2:?folder of particle_reference} scenes=${3:?test particle scenes}
out=${4:?output directory}
mkdir -p "$out/dumps"
: >"$out/orders.txt"
for scene in orbit_order orbit_drag_order; do
  for integrator in euler semi-implicit verlet rk4; do
    case $integrator in
      euler | semi-implicit) runs="64 128 256" frames="--frames 4 --dt 0.7853981634" order=1 ;;
      verlet) runs="8 16 32" frames="--frames 1 --dt 3.14159265" order=2 ;;
      *) runs="8 16 32" frames="--frames 1 --dt 3.14159265" order=4 ;;
    esac
    if [ "$scene" = orbit_drag_order ] && [ "$integrator" = rk4 ]; then order=2; fi # the drag split's order
    dumps=()
    for n in $runs; do
      d="$out/dumps/${scene}_${integrator}_$n.json"
      "$bin/11_compute_particles" --headless --validation strict --size 16x16 $frames --substeps "$n" \
        --integrator "$integrator" --scene "$scenes/$scene.json" --dump-particles "$d" >/dev/null
      dumps+=("$d")
    done
    echo "== $scene $integrator" >>"$out/orders.txt"
    "$tools/particle_reference" order "$scenes/$scene.json" "${dumps[@]}" --order "$order" >>"$out/orders.txt" || true
  done
done
rm -r "$out/dumps"
cat "$out/orders.txt"
