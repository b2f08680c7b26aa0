#!/usr/bin/env bash
# Parts of bench/gpu_run.sh, each under its own time limit, packing what is done after each so
# that a run cut short still returns every stage it finished (run from the repository root, after
# bench/pack_for_gpu.sh has filled .gpu/ and it was copied along):
#   bench/gpu_stages.sh OUTDIR TARBALL STAGE:SECONDS...
# Stages: device (the device report and the bandwidth check of the timestamp method), numerics
# (bench/numerics_gpu.sh), particles (bench/particles_gpu.sh to 2^26), accuracy10 and accuracy11
# (accuracy_cost.py on chapter 10's knobs and on chapter 11's and the depth format's), guard_cost
# (bench/guard_cost.py at 1920x1080, 9 repeats), guard_attribution (the same, 7 repeats, with the
# variants of VKT_GUARD_VARIANTS, default bench/guard_attribution.json: where the cost lies), ctest
# (bench/gpu_ctest.sh: CTest itself over the test tree bench/pack_ctest_for_gpu.sh packed, the
# labels in VKT_GPU_CTEST_LABELS, default numerics|10_pbr|11_compute_particles, less those that need
# a display or the build machine's Debian test models), overlay_cost (bench/overlay_cost.py at
# 1920x1080, 9 repeats, against the build in .gpu/base when the pack holds one).
set -uo pipefail
out=${1:?output directory}
tarball=${2:?tarball to pack into}
shift 2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
g=$root/.gpu
mkdir -p "$out"
export LD_LIBRARY_PATH=$g/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} VK_LAYER_PATH=$g/layers
[ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ] && export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
XDG_CACHE_HOME=$(mktemp -d) XDG_RUNTIME_DIR=$(mktemp -d)
export XDG_CACHE_HOME XDG_RUNTIME_DIR PYTHONUNBUFFERED=1
ln -sfn "$g" "$root/.gpu-build"
ten="pbr_msaa,pbr_sample_shading,hdr_target,brdf_variants,shading_precision,precise,number_of_lights,tone_map"
ten="$ten,irradiance_samples,prefilter_samples,BRDF-table_samples,prefiltered_map_size,quality_presets"
stage() {
  case $1 in
  device)
    nvidia-smi --query-gpu=name,driver_version,clocks.max.sm,clocks.max.mem,memory.total --format=csv >"$out/nvidia_smi.csv" 2>&1
    "$g/bin/02_device" --validation strict >"$out/device.txt" 2>&1
    "$g/bin/bandwidth" --validation strict --mib 1024 --repeats 20 --csv "$out/bandwidth.csv" >"$out/bandwidth.txt" 2>&1 ;;
  numerics) bash "$root/bench/numerics_gpu.sh" "$g/bin" "$g/assets" "$out/numerics" ;;
  ctest) bash "$root/bench/gpu_ctest.sh" "$out/ctest" -L "${VKT_GPU_CTEST_LABELS:-numerics|10_pbr|11_compute_particles}" -LE "xvfb|windowed|system_models" ;;
  particles) bash "$root/bench/particles_gpu.sh" "$g/bin" "$g/assets" "$out/particles" 26 24 ;;
  guard_cost) python3 "$root/bench/guard_cost.py" "$root/.gpu-build" "$g/bin/glslangValidator" "$out/guard_cost" --repeats=9 --width=1920 --height=1080 ;;
  guard_attribution) python3 "$root/bench/guard_cost.py" "$root/.gpu-build" "$g/bin/glslangValidator" "$out/guard_attribution" --repeats=7 --width=1920 --height=1080 "--variants=${VKT_GUARD_VARIANTS:-$root/bench/guard_attribution.json}" ;;
  overlay_cost) python3 "$root/bench/overlay_cost.py" "$root/.gpu-build" "$out/overlay_cost" $([ -d "$g/base" ] && echo "$g/base") --repeats=9 --width=1920 --height=1080 ;;
  accuracy10) python3 "$root/bench/accuracy_cost.py" "$root/.gpu-build" "$out/accuracy10" --only=$ten ;;
  accuracy11) python3 "$root/bench/accuracy_cost.py" "$root/.gpu-build" "$out/accuracy11" --only=particle_integrators,depth ;;
  *) echo "unknown stage $1" ;;
  esac
}
for s in "$@"; do
  name=${s%%:*} limit=${s##*:}
  start=$(date +%s)
  timeout "$limit" bash -c "$(declare -f stage); $(declare -p out g root ten); stage $name" >"$out/$name.log" 2>&1
  echo "$name: exit $? after $(($(date +%s) - start)) s"
  tail -n 40 "$out/$name.log"
  tar czf "$tarball" --exclude="*.pfm" -C "$(dirname "$out")" "$(basename "$out")"
done
