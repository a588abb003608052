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
}  // namespace

const LinalgKernels& linalg_kernels_for(Isa isa) {
  if (!isa_available(isa)) return kScalar;
  switch (isa) {
#ifdef UBD_HAVE_SSE41
    case Isa::Sse41: return kSse41;
#endif
#ifdef UBD_HAVE_AVX2
    case Isa::Avx2: return kAvx2;
#endif
#ifdef UBD_HAVE_NEON
    case Isa::Neon: return kNeon;
#endif
    default: return kScalar;
  }
}

const LinalgKernels& linalg_kernels() { return linalg_kernels_for(active_isa()); }

}  // namespace ubd
