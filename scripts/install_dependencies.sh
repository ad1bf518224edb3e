#!/usr/bin/env bash
# Installs the Debian 12 packages stylet builds, tests and plots with. Skips apt when all are present.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev gnuplot-nox clang-format clang
          libsimbody-dev libosmesa6-dev libpng-dev libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
          libopencv-dev time slurm-wlm munge pybind11-dev python3-pybind11 python3-numpy python3-pytest
          python3-matplotlib libfcl-dev libassimp-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "dependencies: all installed"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "dependencies: installing ${missing[*]}"
$sudo apt-get -o DPkg::Lock::Timeout=900 update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get -o DPkg::Lock::Timeout=900 install -y -qq "${missing[@]}" > /dev/null
