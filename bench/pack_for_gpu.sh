#!/usr/bin/env bash
# Packs what bench/gpu_run.sh needs on a machine that has a GPU driver but none of the project's
# libraries: the release build's programs, shaders and assets, the Vulkan loader, the Khronos
# validation layer and the shared libraries the programs link, into .gpu/ (git-ignored).
#   bench/pack_for_gpu.sh [BUILD_DIR]    (default build/release)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
dest=$root/.gpu
rm -rf "$dest"; mkdir -p "$dest/lib" "$dest/layers"
cp -r "$build/bin" "$build/shaders" "$build/assets" "$dest/"
# The double-precision reference of chapter 10 (a test program), where the build has tests.
[ -x "$build/tests/pbr_reference" ] && cp "$build/tests/pbr_reference" "$dest/bin/"
# Chapter 11's physics reference and its test scenes, likewise.
[ -x "$build/tests/particle_reference" ] && cp "$build/tests/particle_reference" "$dest/bin/"
# Chapter 10's environment light in double (the accuracy benchmark's sample-count knobs).
[ -x "$build/tests/ibl_reference" ] && cp "$build/tests/ibl_reference" "$dest/bin/"
# Chapter 10's tone maps in double (the accuracy benchmark's tone-map knob).
[ -x "$build/tests/tonemap_reference" ] && cp "$build/tests/tonemap_reference" "$dest/bin/"
# The image comparer, and the shader compiler bench/guard_cost.py builds its unguarded shaders with.
[ -x "$build/tests/imgcheck" ] && cp "$build/tests/imgcheck" "$dest/bin/"
cp "$(command -v glslangValidator)" "$dest/bin/"
mkdir -p "$dest/assets/test_particles" && cp "$root"/tests/data/particles/*.json "$dest/assets/test_particles/"
strip --strip-unneeded "$dest"/bin/* # with -g, or even with symbols, it would not fit what travels to the machine
rm -f "$dest"/shaders/*.d
. "$root/bench/gpu_runtime.sh"
copy_gpu_runtime "$dest/lib" "$dest/layers" "$dest"/bin/*
du -sh "$dest"
