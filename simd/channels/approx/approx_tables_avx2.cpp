// The AVX2 rcp/rsqrt state (simd/channels/approx/approx_state.h) and its test switch
// (simd/channels/approx/approx_control_avx2.h): simd/channels/approx/approx_check_vector.h bound to
// the AVX2 lanes, so that this CPU's AVX2 rcpps / rsqrtps are the ones checked.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_check_vector.h"
#include "simd/channels/approx/approx_control_avx2.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {

bool approx_hardware_agrees() { return approx_check_vector::HardwareApprox<Lanes, approx_state>::agrees(); }
void allow_approx_hardware(bool allow) { approx_check_vector::HardwareApprox<Lanes, approx_state>::allow(allow); }
ApproxState approx_state() { return approx_check_vector::HardwareApprox<Lanes, approx_state>::state(); }

}  // namespace ubd::avx2
