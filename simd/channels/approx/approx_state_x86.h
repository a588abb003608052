// The state behind the x86 rcp/rsqrt emulation (simd/channels/approx/approx_avx2.h for 8 lanes,
// simd/channels/approx/approx_avx512.h for 16): the reference tables and whether this CPU's
// rcpps/rsqrtps may be used. Plain C++ declarations of out-of-line functions
// (approx_tables_avx2.cpp), no intrinsics and nothing inline: includable from a file
// built with any x86 flags without an ISA-flagged copy of anything reaching the linker.
#pragma once

#include <cstdint>

namespace ubd::avx2 {

// Result bits of reference_rcp(1 + k/4096), k in [0, 4096).
const std::int32_t* rcp_mantissa_table();
// Result bits of reference_rsqrt((1 + k/4096) * 2^p) at index p*4096 + k, p in {0, 1}.
const std::int32_t* rsqrt_mantissa_table();

// The per-call state of the fast path: the tables and whether the instruction may be used.
struct Approx {
  const std::int32_t* rcp;
  const std::int32_t* rsqrt;
  bool hardware;
};
Approx approx_state();

}  // namespace ubd::avx2
