#!/usr/bin/env bash
# Runs every benchmark of a build and rewrites bench/RESULTS.md from the run: per benchmark the
# median CPU time over the repetitions, one column per ISA, ratios against scalar from the same
# run. The file says when, at which commit and on which machine (with its load) it was made.
# Usage: bench/update_results.sh [BUILD_DIR] [REPETITIONS] [MIN_SECONDS]   (default build/release 5 0.5;
# Google Benchmark's --benchmark_min_time for each repetition)
# Benches that find no data (the *_tool_bench ones need ../shared) register nothing and are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
reps=${2:-5}
min_time=${3:-0.5}
out_dir=$(mktemp -d)
trap 'rm -rf "$out_dir"' EXIT
benches=(channels_bench pyramid_parts_bench cascade_bench packed_cascade_tool_bench pose_bench detector_tool_bench
  bundle_tool_bench upperbody_tool_bench)
load_before=$(cut -d' ' -f1 /proc/loadavg)
for b in "${benches[@]}"; do
  exe="$build/bench/$b"
  [ -x "$exe" ] || { echo "skip $b: not built" >&2; continue; }
  echo "running $b" >&2
  "$exe" --benchmark_repetitions="$reps" --benchmark_min_time="$min_time" --benchmark_report_aggregates_only=true \
    --benchmark_out="$out_dir/$b.json" --benchmark_out_format=json > /dev/null
done
load_after=$(cut -d' ' -f1 /proc/loadavg)
commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD -- engine simd platform bench || commit="$commit + uncommitted changes"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
python3 - "$out_dir" "$reps" "$min_time" "$commit" "$cpu" "$(nproc)" "$load_before" "$load_after" \
  > bench/RESULTS.md <<'PY'
import datetime, glob, json, os, sys

out_dir, reps, min_time, commit, cpu, cores, load_before, load_after = sys.argv[1:]
isas = ["scalar", "sse41", "avx2", "avx512", "neon"]
print("# Benchmark results")
print()
print("Written by `bench/update_results.sh` (do not edit by hand; run the script again). "
      f"{datetime.date.today().isoformat()}, commit {commit}, {cpu}, {cores} cores, "
      f"load average {load_before} before and {load_after} after the run. "
      f"Each figure is the median CPU time per iteration over {reps} repetitions of at least {min_time} s, "
      "in ms; in brackets "
      "the speed-up over scalar in the same run.")
for path in sorted(glob.glob(os.path.join(out_dir, "*.json"))):
    with open(path) as f:
        data = json.load(f)
    rows, columns = {}, []
    for b in data.get("benchmarks", []):
        if b.get("aggregate_name") != "median":
            continue
        parts = [p for p in b["run_name"].split("/") if p != "real_time"]
        # ".../avx2" or ".../avx2_tables": the ISA is a column, a variant of it part of the row.
        isa, _, variant = parts[-1].partition("_")
        if isa in isas:
            name = "/".join(parts[:-1]) + (f" ({variant})" if variant else "")
        else:
            isa, name = "-", "/".join(parts)
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        rows.setdefault(name, {})[isa] = b["cpu_time"] * scale
        if isa not in columns:
            columns.append(isa)
    if not rows:
        continue
    columns.sort(key=lambda c: isas.index(c) if c in isas else -1)
    print()
    print(f"## {os.path.basename(path)[:-5]}")
    print()
    print("| benchmark | " + " | ".join(columns) + " |")
    print("|---|" + "---|" * len(columns))
    for name, by_isa in rows.items():
        cells = []
        for c in columns:
            if c not in by_isa:
                cells.append("")
                continue
            ms = by_isa[c]
            cell = f"{ms:.3g}"
            if c not in ("scalar", "-") and "scalar" in by_isa and ms > 0:
                cell += f" ({by_isa['scalar'] / ms:.1f}x)"
            cells.append(cell)
        print(f"| `{name}` | " + " | ".join(cells) + " |")
PY
echo "wrote bench/RESULTS.md" >&2
