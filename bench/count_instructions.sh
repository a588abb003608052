#!/usr/bin/env bash
# Deterministic cost of detection: the instructions executed inside Detector::detect (callgrind's
# Ir) over a folder of frames, for one ubd binary, ISA and model. Where the shared machine's timings
# move by 10% from run to run, two builds' counts compare to a fraction of a percent; what counts
# cannot see (cache misses, code placement, instruction latency) still needs timed runs.
# valgrind has no AVX-512: scalar, sse41 and avx2 only.
# Usage: bench/count_instructions.sh UBD_BINARY ISA MODEL [FRAMES_DIR]
#   (default frames: ../shared/data/sequences/peds30, 30 frames of 640x480)
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 UBD_BINARY ISA MODEL [FRAMES_DIR]" >&2; exit 2; }
binary=$1 isa=$2 model=$3
frames=${4:-$(dirname "$0")/../../shared/data/sequences/peds30}
command -v valgrind > /dev/null || { echo "$0: valgrind not installed (apt-get install valgrind)" >&2; exit 1; }
[ -x "$binary" ] || { echo "$0: $binary is not an executable" >&2; exit 1; }
[ -d "$frames" ] || { echo "$0: no frames folder $frames" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if ! valgrind --tool=callgrind --callgrind-out-file="$out/cg" --toggle-collect='ubd::Detector::detect*' \
  "$binary" detect --isa "$isa" --no-pose --every-frame --model "$model" "$frames" > /dev/null 2> "$out/err"; then
  grep -v '^==' "$out/err" >&2
  exit 1
fi
ir=$(callgrind_annotate "$out/cg" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
[ -n "$ir" ] && [ "$ir" != 0 ] || { echo "$0: no instructions counted (did detect run?)" >&2; exit 1; }
echo "$ir"
