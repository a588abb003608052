// main() of the benchmark programs that register their benchmarks at run time (one per ISA and
// part): registers them, then runs what the command line selects.
#pragma once

#include <benchmark/benchmark.h>

namespace ubd::bench {

inline int run_benchmarks(int argc, char** argv, void (*register_all)()) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace ubd::bench
