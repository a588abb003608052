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
#ifdef UBD_HAVE_NEON
const CascadeKernels kNeon = {neon::cascade_depth2, scalar::cascade_general};
#endif
}  // namespace

const CascadeKernels& cascade_kernels_for(Isa isa) {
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

const CascadeKernels& cascade_kernels() { return cascade_kernels_for(active_isa()); }

}  // namespace ubd
