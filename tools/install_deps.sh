#!/usr/bin/env bash
# Installs the Debian 12 packages tavs needs to build, run and test. Idempotent: does nothing
# when every package is already installed.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libopenimageio-dev openimageio-tools
  libcairo2-dev fonts-dejavu-core
  librenderdoc-dev renderdoccmd
  libgtest-dev libgmock-dev
  clang-14 libfuzzer-14-dev
  xvfb xauth
)
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
