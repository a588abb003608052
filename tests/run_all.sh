#!/usr/bin/env bash
# Builds and runs the whole test suite: native release, ASan+UBSan, ThreadSanitizer (two threads
# sharing one model: threads_test), scalar-only, aarch64 and
# armhf (NEON, under qemu-user), a bounded libFuzzer run of every fuzz target (tests/fuzz), and
# the format check (tests/check_format.sh: clang-format and the 120-column limit).
# Usage: tests/run_all.sh [preset...]   (default: all of them; `format` names the format check)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(format release asan tsan scalar aarch64 armhf fuzz)

for p in "${presets[@]}"; do
  if [ "$p" = format ]; then
    echo "=== format check ==="
    tests/check_format.sh
    continue
  fi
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
