#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing; non-interactive, idempotent),
# then configures and builds with the given CMake preset (default: release).
#   scripts/setup.sh [preset]
set -euo pipefail
preset=${1:-release}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake ninja-build pkg-config git clang-format python3
  python3-numpy python3-skimage python3-matplotlib
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools spirv-tools
  libglfw3-dev libglm-dev libstb-dev libtinyobjloader-dev libx11-dev
  nlohmann-json3-dev libtinygltf-dev libimgui-dev
  libgtest-dev
  clang libclang-rt-14-dev
  xvfb xdotool x11-utils
  assimp-testmodels
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cd "$root"
cmake --preset "$preset"
cmake --build --preset "$preset"
