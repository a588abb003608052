#include "simd/linalg_kernels.h"

namespace ubd {
namespace {
const LinalgKernels kScalar = {scalar::dot, scalar::matvec};
#ifdef UBD_HAVE_SSE41
const LinalgKernels kSse41 = {sse41::dot, sse41::matvec};
#endif
#ifdef UBD_HAVE_AVX2
const LinalgKernels kAvx2 = {avx2::dot, avx2::matvec};
#endif
#ifdef UBD_HAVE_NEON
const LinalgKernels kNeon = {neon::dot, neon::matvec};
#endif
const IsaTables<LinalgKernels> kTables{&kScalar, UBD_IF_SSE41(&kSse41), UBD_IF_AVX2(&kAvx2), UBD_IF_NEON(&kNeon)};
}  // namespace

const LinalgKernels& linalg_kernels_for(Isa isa) { return kTables.for_isa(isa); }

const LinalgKernels& linalg_kernels() { return linalg_kernels_for(active_isa()); }

}  // namespace ubd
