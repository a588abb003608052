#!/usr/bin/env bash
# Builds and runs the whole test suite: native release, ASan+UBSan, ThreadSanitizer (two threads
# sharing one model: threads_test), scalar-only, aarch64 and
# armhf (NEON, under qemu-user), and a bounded libFuzzer run of every fuzz target (tests/fuzz).
# Usage: tests/run_all.sh [preset...]   (default: all of them)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(release asan tsan scalar aarch64 armhf fuzz)

for p in "${presets[@]}"; do
  echo "=== preset $p ==="
  cmake --preset "$p" > /dev/null
  cmake --build --preset "$p" -j "$jobs"
  if [ "$p" = fuzz ]; then
    tests/fuzz/run_fuzzers.sh build/fuzz "${UBD_FUZZ_SECONDS:-15}"
  else
    ctest --preset "$p" -j "$jobs"
  fi
done
echo "=== all test presets passed: ${presets[*]} ==="
