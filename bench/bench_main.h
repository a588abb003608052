// main() of the benchmark programs: Google Benchmark's flags are read first, and a flag it does
// not know is a one-line error and exit status 1 (a typo must not run, or skip, every benchmark
// silently); then the benchmarks registered at run time (one per ISA and part) run as selected.
#pragma once

#include <benchmark/benchmark.h>

namespace ubd::bench {

// Reads (and removes) Google Benchmark's flags; false, after one stderr line per flag, when
// flags it does not know are left.
inline bool read_benchmark_flags(int* argc, char** argv) {
  benchmark::Initialize(argc, argv);
  return !benchmark::ReportUnrecognizedArguments(*argc, argv);
}

// Runs the registered benchmarks that the flags select.
inline int run_selected_benchmarks() {
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

inline int run_benchmarks(int argc, char** argv, void (*register_all)()) {
  if (!read_benchmark_flags(&argc, argv)) return 1;
  register_all();
  return run_selected_benchmarks();
}

}  // namespace ubd::bench
