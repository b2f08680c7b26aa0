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
mkdir -p "$dest/assets/test_particles" && cp "$root"/tests/data/particles/*.json "$dest/assets/test_particles/"
strip --strip-unneeded "$dest"/bin/* # with -g, or even with symbols, it would not fit what travels to the machine
rm -f "$dest"/shaders/*.d
# Every shared library the programs need, except the C library and the dynamic loader, which must
# come from the machine itself.
for f in "$dest"/bin/*; do ldd "$f"; done | awk '$3 ~ /^\// {print $3}' | sort -u | while read -r lib; do
  case "$(basename "$lib")" in libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|ld-linux*) ;; *) cp -L "$lib" "$dest/lib/" ;; esac
done
# NVIDIA's Vulkan driver is libGLX_nvidia.so.0, which needs glvnd's dispatch libraries: without
# them the loader reports "Could not get 'vkCreateInstance' via 'vk_icdGetInstanceProcAddr'".
for lib in libGLdispatch.so.0 libGLX.so.0 libEGL.so.1 libOpenGL.so.0 libGL.so.1; do
  [ -e "/usr/lib/x86_64-linux-gnu/$lib" ] && cp -L "/usr/lib/x86_64-linux-gnu/$lib" "$dest/lib/"
done
cp -L /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so "$dest/layers/"
sed 's#"library_path": *"[^"]*"#"library_path": "./libVkLayer_khronos_validation.so"#' \
  /usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json >"$dest/layers/VkLayer_khronos_validation.json"
du -sh "$dest"
