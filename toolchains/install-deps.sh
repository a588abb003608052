#!/usr/bin/env bash
# Installs, on Debian bookworm, everything the build, the tests and the cross builds need
# (Python module: pybind11, NumPy; ROS node: Debian's ROS 1 Noetic packages, roscore from ros-core).
# Idempotent; needs root (or sudo). Skips apt entirely when every package is already there.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config git
  libeigen3-dev libopencv-dev libopencv-contrib-dev opencv-data libmatio-dev
  libgtest-dev libbenchmark-dev
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user
  clang libclang-rt-14-dev clang-format
  pybind11-dev python3-dev python3-numpy
  libroscpp-dev libsensor-msgs-dev libstd-msgs-dev ros-std-msgs libimage-transport-dev libcv-bridge-dev
  python3-genmsg python3-gencpp python3-genpy ros-core)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
