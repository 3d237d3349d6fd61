#!/usr/bin/env bash
# Configures and builds sphst (Release) in ./build: every target, or the targets given
# (ci/demo.sh builds only `sphst`). Python scripts run with /usr/bin/python3, the interpreter
# that has Debian's numpy and matplotlib.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
if [ $# -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
