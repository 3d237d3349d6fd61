#!/usr/bin/env bash
# Sets up, builds and runs every test except those labelled "study".
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/setup.sh
bash ci/build.sh
ctest --test-dir build -LE study --output-on-failure -j "$(nproc)"
