#!/usr/bin/env bash
# Sets up, builds and runs every test except those labelled "study".
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/setup.sh libgtest-dev libbenchmark-dev python3-scipy python3-mpmath python3-markdown
bash ci/build.sh
ctest --test-dir build -LE study --output-on-failure -j "$(nproc)"
