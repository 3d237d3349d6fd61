#!/usr/bin/env bash
# Configures and builds sphst (Release) in ./build: every target with the tests and benchmarks,
# or with --program-only just the program (ci/demo.sh: no test or benchmark packages needed).
# Python scripts run with /usr/bin/python3, the interpreter that has Debian's numpy and matplotlib.
set -euo pipefail
cd "$(dirname "$0")/.."
testing=ON
if [ "${1:-}" = "--program-only" ]; then
  testing=OFF
  set -- sphst
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 -DBUILD_TESTING=$testing \
      -DSPHST_BENCHMARKS=$testing
if [ $# -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
