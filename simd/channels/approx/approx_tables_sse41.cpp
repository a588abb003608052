// The SSE4.1 rcp/rsqrt state (simd/channels/approx/approx_state.h) and its test switch
// (simd/channels/approx/approx_control_sse41.h): simd/channels/approx/approx_check_vector.h bound to
// the SSE4.1 lanes, so that this CPU's SSE4.1 rcpps / rsqrtps are the ones checked.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include "simd/channels/approx/approx_check_vector.h"
#include "simd/channels/approx/approx_control_sse41.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {

bool approx_hardware_agrees() { return approx_check_vector::HardwareApprox<Lanes, approx_state>::agrees(); }
void allow_approx_hardware(bool allow) { approx_check_vector::HardwareApprox<Lanes, approx_state>::allow(allow); }
ApproxState approx_state() { return approx_check_vector::HardwareApprox<Lanes, approx_state>::state(); }

}  // namespace ubd::sse41
