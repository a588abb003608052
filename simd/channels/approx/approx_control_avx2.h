// Test/benchmark control of the AVX2 rcp/rsqrt emulation (simd/channels/approx/approx_vector.h):
// whether the hardware instruction passed its check on this CPU, and a switch to force
// the table gathers (so that both paths are tested against scalar). Plain C++, no AVX2
// types: includable from any translation unit, call only when UBD_HAVE_AVX2.
#pragma once

namespace ubd::avx2 {

// rcpps/rsqrtps agree with the reference tables on this CPU (checked once, lazily).
bool approx_hardware_agrees();
// false: always gather from the tables; true (default): use the instruction when it agrees.
void allow_approx_hardware(bool allow);

}  // namespace ubd::avx2
