#include "simd/cascade_kernels.h"

namespace ubd {
namespace {
// The vector tables take the scalar general scan: only depth-2 cascades have vector scans.
template <decltype(scalar::cascade_depth2)* kDepth2>
const CascadeKernels kTable = {kDepth2, scalar::cascade_general};
const IsaTables<CascadeKernels> kTables{&kTable<scalar::cascade_depth2>, UBD_IF_SSE41(&kTable<sse41::cascade_depth2>),
                                        UBD_IF_AVX2(&kTable<avx2::cascade_depth2>),
                                        UBD_IF_NEON(&kTable<neon::cascade_depth2>),
                                        UBD_IF_AVX512(&kTable<avx512::cascade_depth2>)};
}  // namespace

const CascadeKernels& cascade_kernels_for(Isa isa) { return kTables.for_isa(isa); }

const CascadeKernels& cascade_kernels() { return cascade_kernels_for(active_isa()); }

}  // namespace ubd
