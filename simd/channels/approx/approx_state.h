// The state behind the vector rcp/rsqrt emulation (simd/channels/approx/approx_vector.h): the
// reference tables and whether this CPU's rcpps/rsqrtps may be used. Plain C++ declarations of
// out-of-line functions (approx_tables_<isa>.cpp), no intrinsics and nothing inline: includable
// from a file built with any ISA's flags without an ISA-flagged copy of anything reaching the
// linker.
#pragma once

#include <cstdint>

namespace ubd {

// The per-call state of the fast path, fetched once per kernel call (not per vector).
struct ApproxState {
  // Result bits of reference_rcp(1 + k/4096), k in [0, 4096).
  const std::int32_t* rcp;
  // Result bits of reference_rsqrt((1 + k/4096) * 2^p) at index p*4096 + k, p in {0, 1}.
  const std::int32_t* rsqrt;
  // This CPU's rcpps/rsqrtps give the table values and may replace the lookups.
  bool hardware;
};

namespace sse41 {
ApproxState approx_state();
}
namespace avx2 {
ApproxState approx_state();  // also AVX-512's: the same instructions, checked once
}
namespace neon {
ApproxState approx_state();  // the tables only (vrecpe/vrsqrte give other values)
}

}  // namespace ubd
