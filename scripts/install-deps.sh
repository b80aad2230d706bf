#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and run. Idempotent: it
# only calls apt-get when something is missing. The list below is the one place it lives.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git
  # container (lfmformat) and tools (libcli11-dev: the command lines, lfm_cli)
  libdraco-dev libzstd-dev nlohmann-json3-dev zlib1g-dev libcli11-dev
  # shaders and Vulkan (renderer, app, tests on lavapipe)
  glslang-tools glslang-dev spirv-tools libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers
  libglfw3-dev libglm-dev xvfb
  # converter (offline); openimageio-tools because OpenImageIO's CMake config checks its tools exist
  libtinygltf-dev libopenimageio-dev openimageio-tools libembree-dev libmeshoptimizer-dev libeigen3-dev libcgal-dev libsquish-dev libstb-dev
  # tests and fuzzing; python3 formats scripts/table62.sh output
  python3
  libgtest-dev clang-14 libclang-rt-14-dev libfuzzer-14-dev
  # distributed conversion (mpirun -np N lfmconvert; offline/distribute/, tests/offline/mpi_conversion_test.cpp)
  libopenmpi-dev openmpi-bin
  # colmap: its model_converter makes the binary models the COLMAP tests read (ColmapModelConverter.*)
  colmap
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
else
  sudo_cmd=()
fi
echo "install-deps: installing ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
