#!/bin/sh
# CTest check (bench/CMakeLists.txt): the benchmark program $1, given a flag it does not know,
# prints one line on stderr and exits with status 1, without running anything.
err=$("$1" --no-such-flag 2>&1 >/dev/null)
rc=$?
printf '%s\n' "$err"
[ "$rc" -eq 1 ] || { echo "exit status $rc, expected 1"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "expected one line on stderr"; exit 1; }
