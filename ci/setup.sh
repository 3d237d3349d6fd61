#!/usr/bin/env bash
# Installs what sphst needs to build and run the program on a fresh Debian 12 machine (as root),
# only if missing, and the extra packages given as arguments: ci/test.sh adds the test and report
# packages (GoogleTest, Google Benchmark, scipy, mpmath, markdown), ci/sanitize.sh its compilers.
set -euo pipefail
packages=(cmake g++ make git pkg-config libomp-dev libeigen3-dev libvtk9-dev libtomlplusplus-dev libcli11-dev
          nlohmann-json3-dev python3-numpy python3-matplotlib "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "ci/setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
