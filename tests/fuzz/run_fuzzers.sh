#!/usr/bin/env bash
# Runs every libFuzzer target of a `fuzz` build for a bounded time each.
# Usage: tests/fuzz/run_fuzzers.sh <build dir> <seconds per fuzzer>
# Exit status non-zero when a fuzzer crashes (the crashing input is left in <build dir>/fuzz/).
set -euo pipefail
build=${1:?usage: run_fuzzers.sh <build dir> <seconds>}
seconds=${2:?usage: run_fuzzers.sh <build dir> <seconds>}
# Absolute, because each fuzzer runs from inside the build's fuzz/ directory.
build=$(cd "$build" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
fuzz_dir="$build/fuzz"
[ -d "$fuzz_dir" ] || { echo "run_fuzzers: no $fuzz_dir (build the fuzz preset first)" >&2; exit 2; }

# Seed corpus: small checked-in blobs (fast to mutate; a two-member bundle among them) and the
# shipped ones, each as is, with the "reseal CRC" mode byte and with "reseal the members' CRCs too".
corpus="$fuzz_dir/corpus_blob_reader"
mkdir -p "$corpus"
for blob in "$here"/seeds/*.ubm "$repo"/models/shipped/*.ubm; do
  [ -f "$blob" ] || continue
  name=$(basename "$blob" .ubm)
  { printf '\x00'; cat "$blob"; } > "$corpus/$name.plain"
  { printf '\x01'; cat "$blob"; } > "$corpus/$name.reseal"
  { printf '\x03'; cat "$blob"; } > "$corpus/$name.reseal_members"  # bundles: members' CRCs too
done

status=0
for fuzzer in "$fuzz_dir"/*_fuzzer; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  seeds="$fuzz_dir/corpus_${name%_fuzzer}"
  mkdir -p "$seeds"
  echo "=== $name for ${seconds}s ==="
  # -max_len above the largest seed so whole blobs can be mutated; artifacts next to the build.
  if ! (cd "$fuzz_dir" && "$fuzzer" -max_total_time="$seconds" -max_len=400000 -rss_limit_mb=2048 \
          -print_final_stats=1 "$seeds" 2>&1 | tail -n 25); then
    echo "run_fuzzers: $name FAILED (see crash-* in $fuzz_dir)" >&2
    status=1
  fi
done
exit $status
