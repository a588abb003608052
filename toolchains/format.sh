#!/usr/bin/env bash
# Formats, in place, every C/C++ source that tests/check_format.sh checks (.clang-format; paths
# in .clang-format-ignore are left alone). Long comments and strings it cannot fix are for the
# check to report.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t sources < <(tests/check_format.sh --list)
clang-format -i "${sources[@]}"
echo "formatted ${#sources[@]} files"
