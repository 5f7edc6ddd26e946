#!/usr/bin/env bash
# Installs svo's build and test dependencies from Debian bookworm packages.
# Idempotent: packages already installed are skipped, and apt is not touched when
# nothing is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3
  libglm-dev python3-glad libglfw3-dev catch2 libstb-dev
  libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libglx-mesa0 mesa-utils-bin
  libopenvdb-dev libboost-iostreams-dev zlib1g-dev
  libmeshoptimizer-dev gltfpack
  xvfb xauth
  libimgui-dev
  libembree-dev
  python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
