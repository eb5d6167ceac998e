#!/usr/bin/env bash
# Installs the Debian packages the testbed needs (only those missing) and builds what is stale.
# Used by tools/paper.sh, tools/test.sh and tools/bench.sh (which names its own packages as
# arguments); safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ clang libclang-rt-dev make ninja-build pkg-config
  libmujoco-dev libqhull-dev libeigen3-dev liburdfdom-dev libtinyxml-dev
  libosmesa6-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libpng-dev
  libdeflate-dev
  parallel python3-matplotlib clang-format ffmpeg slurm-wlm munge ccache "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

tools/build.sh build -DCMAKE_BUILD_TYPE=Release -DTESTBED_BUILD_TESTS=ON
