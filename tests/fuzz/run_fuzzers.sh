#!/usr/bin/env bash
# Runs every libFuzzer target of a `fuzz` build for a bounded time each, from small seed corpora
# (tests/fuzz/seeds/ and the shipped blobs). Total time: about <seconds> x 7 targets plus start-up;
# tests/run_all.sh uses 15 s each: 7 x 15 s plus about 1 s of start-up each, about 2 minutes
# (UBD_FUZZ_SECONDS overrides). The fuzz build itself took 2 min 20 s cold on the 2 shared cores
# here, seconds with a warm ccache.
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

# Seed corpora. Blob targets take a leading mode byte (bit 0: recompute the CRC); the detector
# target takes 4 bytes of frame parameters (width, height, pixel seed, ISA) before the blob.
seed() { mkdir -p "$fuzz_dir/corpus_$1"; }
seed blob_reader; seed detector; seed pose_blob; seed image_header; seed mat_importer; seed box_csv; seed pos_boxes_csv
for blob in "$here"/seeds/*.ubm "$repo"/models/shipped/*.ubm; do
  [ -f "$blob" ] || continue
  name=$(basename "$blob" .ubm)
  kind=$(od -An -tu4 -j12 -N4 "$blob" | tr -d ' ')  # model kind: 1 detector, 2 pose
  if [ "$kind" = 2 ]; then
    [ "$(stat -c %s "$blob")" -le 400000 ] || continue  # the shipped 1.6 MB pose blob is too slow to mutate
    { printf '\x00'; cat "$blob"; } > "$fuzz_dir/corpus_pose_blob/$name.plain"
    { printf '\x01'; cat "$blob"; } > "$fuzz_dir/corpus_pose_blob/$name.reseal"
    continue
  fi
  { printf '\x00'; cat "$blob"; } > "$fuzz_dir/corpus_blob_reader/$name.plain"
  { printf '\x01'; cat "$blob"; } > "$fuzz_dir/corpus_blob_reader/$name.reseal"
  # bundles: the members' CRCs too
  { printf '\x03'; cat "$blob"; } > "$fuzz_dir/corpus_blob_reader/$name.reseal_members"
  { printf '\x60\xa0\x01\x00'; cat "$blob"; } > "$fuzz_dir/corpus_detector/$name.scalar"
  { printf '\x40\x80\x02\x02'; cat "$blob"; } > "$fuzz_dir/corpus_detector/$name.avx2"
done
cp "$here"/seeds/images/* "$fuzz_dir/corpus_image_header/"
cp "$repo"/tests/golden/AcfInriaDetector.mat "$fuzz_dir/corpus_mat_importer/"
printf 'image,x,y,w,h\na.png,10,20.5,64,64\n/abs/b.jpg,-1e3,0,1e-3,7\r\n\n' > "$fuzz_dir/corpus_box_csv/rows.csv"
cp "$here"/seeds/pos_boxes/* "$fuzz_dir/corpus_pos_boxes_csv/"  # leading byte: the box limit

status=0
for fuzzer in "$fuzz_dir"/*_fuzzer; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  seeds="$fuzz_dir/corpus_${name%_fuzzer}"
  mkdir -p "$seeds"
  echo "=== $name for ${seconds}s ==="
  # -max_len above the largest seed so whole blobs can be mutated; allocations capped so that a
  # claimed dimension shows as a finding, not as a machine out of memory.
  if ! (cd "$fuzz_dir" && "$fuzzer" -max_total_time="$seconds" -max_len=400000 -rss_limit_mb=2048 \
          -malloc_limit_mb=1024 -timeout=20 -print_final_stats=1 "$seeds" 2>&1 | tail -n 25); then
    echo "run_fuzzers: $name FAILED (see crash-* in $fuzz_dir)" >&2
    status=1
  fi
done
exit $status
