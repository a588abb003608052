#include "simd/cascade_kernels.h"

namespace ubd {
namespace {
// The vector tables take the scalar general scan: only packed (complete) trees have vector scans.
template <CascadeDepth2Fn kDepth2, CascadePackedFn<3> kDepth3, CascadePackedFn<4> kDepth4>
const CascadeKernels kTable = {kDepth2, kDepth3, kDepth4, scalar::cascade_general};
#define UBD_CASCADE_TABLE(ns) (&kTable<ns::cascade_depth2, ns::cascade_depth3, ns::cascade_depth4>)
const IsaTables<CascadeKernels> kTables{UBD_CASCADE_TABLE(scalar), UBD_IF_SSE41(UBD_CASCADE_TABLE(sse41)),
                                        UBD_IF_AVX2(UBD_CASCADE_TABLE(avx2)), UBD_IF_NEON(UBD_CASCADE_TABLE(neon)),
                                        UBD_IF_AVX512(UBD_CASCADE_TABLE(avx512))};
#undef UBD_CASCADE_TABLE
}  // namespace

const CascadeKernels& cascade_kernels_for(Isa isa) { return kTables.for_isa(isa); }

const CascadeKernels& cascade_kernels() { return cascade_kernels_for(active_isa()); }

}  // namespace ubd
