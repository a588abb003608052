#include "simd/cascade_kernels.h"

namespace ubd {
namespace {
const CascadeKernels kScalar = {scalar::cascade_depth2, scalar::cascade_general};
#ifdef UBD_HAVE_SSE41
const CascadeKernels kSse41 = {sse41::cascade_depth2, scalar::cascade_general};
#endif
#ifdef UBD_HAVE_AVX2
const CascadeKernels kAvx2 = {avx2::cascade_depth2, scalar::cascade_general};
#endif
#ifdef UBD_HAVE_AVX512
const CascadeKernels kAvx512 = {avx512::cascade_depth2, scalar::cascade_general};
#endif
#ifdef UBD_HAVE_NEON
const CascadeKernels kNeon = {neon::cascade_depth2, scalar::cascade_general};
#endif
const IsaTables<CascadeKernels> kTables{&kScalar, UBD_IF_SSE41(&kSse41), UBD_IF_AVX2(&kAvx2), UBD_IF_NEON(&kNeon),
                                        UBD_IF_AVX512(&kAvx512)};
}  // namespace

const CascadeKernels& cascade_kernels_for(Isa isa) { return kTables.for_isa(isa); }

const CascadeKernels& cascade_kernels() { return cascade_kernels_for(active_isa()); }

}  // namespace ubd
