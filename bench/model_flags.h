// The flags of the benchmarks that run detector blobs over a folder of frames: --frames DIR and
// --model NAME=BLOB (repeatable), read before Google Benchmark's own (then read too).
#pragma once

#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_main.h"
#include "bench/sequence_frames.h"

namespace ubd::bench {

struct ModelFlags {
  std::string frames_dir = peds30_dir();
  std::vector<std::pair<std::string, std::string>> models;  // NAME, BLOB path
};

// 0 when every flag was understood, else the exit status (after a line on stderr): 2 for a
// --model that is not NAME=BLOB, 1 for a flag Google Benchmark does not know either.
inline int read_model_flags(int argc, char** argv, ModelFlags* out) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      out->frames_dir = argv[++i];
      continue;
    }
    if (std::strcmp(argv[i], "--model") == 0 && i + 1 < argc) {
      const std::string spec = argv[++i];
      const std::size_t eq = spec.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
        std::fprintf(stderr, "--model expects NAME=BLOB, got '%s'\n", spec.c_str());
        return 2;
      }
      out->models.emplace_back(spec.substr(0, eq), spec.substr(eq + 1));
      continue;
    }
    rest.push_back(argv[i]);
  }
  int n = static_cast<int>(rest.size());
  return read_benchmark_flags(&n, rest.data()) ? 0 : 1;
}

}  // namespace ubd::bench
