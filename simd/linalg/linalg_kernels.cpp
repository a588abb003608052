#include "simd/linalg_kernels.h"

namespace ubd {
namespace {
template <decltype(scalar::dot)* kDot, decltype(scalar::matvec)* kMatvec>
const LinalgKernels kTable = {kDot, kMatvec};
const IsaTables<LinalgKernels> kTables{
    &kTable<scalar::dot, scalar::matvec>, UBD_IF_SSE41((&kTable<sse41::dot, sse41::matvec>)),
    UBD_IF_AVX2((&kTable<avx2::dot, avx2::matvec>)), UBD_IF_NEON((&kTable<neon::dot, neon::matvec>))};
}  // namespace

const LinalgKernels& linalg_kernels_for(Isa isa) { return kTables.for_isa(isa); }

const LinalgKernels& linalg_kernels() { return linalg_kernels_for(active_isa()); }

}  // namespace ubd
