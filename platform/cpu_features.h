// CPU feature detection: what the kernels in simd/ may use on this board.
#pragma once

namespace ubd {

struct CpuFeatures {
  bool sse41 = false;
  bool avx2 = false;  // AVX2 and FMA together (the avx2/ kernels assume both)
  bool fma = false;
  bool avx512 = false;  // AVX-512 F, BW, DQ and VL with AVX2 (the avx512/ kernels assume all)
  bool neon = false;
};

// Queried once and cached; safe to call from any thread.
const CpuFeatures& cpu_features();

}  // namespace ubd
