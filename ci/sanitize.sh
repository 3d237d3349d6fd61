#!/usr/bin/env bash
# The sanitizer job: configures the CMake preset "sanitize" (clang++, AddressSanitizer with
# LeakSanitizer, UndefinedBehaviorSanitizer, libFuzzer targets), builds only what the tests
# labelled "sanitize" need (target sphst_sanitize_subset) and runs them, fuzz tests included.
# Build folder: build-sanitize, or $SPHST_SANITIZE_BUILD.
set -euo pipefail
cd "$(dirname "$0")/.."
# clang, libclang-rt-14-dev (libFuzzer and the sanitizer runtimes), llvm (llvm-symbolizer: readable stack traces)
bash ci/setup.sh clang libclang-rt-14-dev llvm libgtest-dev python3-scipy python3-mpmath
build="${SPHST_SANITIZE_BUILD:-build-sanitize}"
cmake --preset sanitize -B "$build"
cmake --build "$build" -j "$(nproc)" --target sphst_sanitize_subset
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" -L sanitize --output-on-failure -j 2
