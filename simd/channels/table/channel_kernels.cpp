// Dispatch of the channel kernel tables: the scalar table always, the others when their
// directory was compiled (UBD_HAVE_* from simd/CMakeLists.txt) and the CPU supports them.
#include "simd/channel_kernels.h"

#include "simd/channels/approx/approx_state.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/channels/lbp/lbp_patterns.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd {

namespace {

constexpr ChannelKernels scalar_reference_table() {
  return {
      scalar::luv,
      scalar::gray,
      scalar::conv_tri,
      scalar::grad_mag,
      scalar::grad_mag_band,
      scalar::grad_mag_band_acos_index,
      scalar::grad_mag_norm,
      scalar::grad_hist,
      scalar::grad_hist_acos_index,
      scalar::lbp,
      scalar::aggregate,
      scalar::resample,
      scalar::multiply,
      scalar::resample_smooth,
  };
}

// The reference table with the portable arithmetic's entries (simd/arithmetic.h), every other
// kernel being the same in both arithmetics.
constexpr ChannelKernels scalar_portable_table() {
  ChannelKernels k = scalar_reference_table();
  k.luv = scalar::portable::luv;
  k.grad_mag = scalar::portable::grad_mag;
  k.grad_mag_band = scalar::portable::grad_mag_band;
  k.grad_mag_band_acos_index = scalar::portable::grad_mag_band_acos_index;
  k.grad_mag_norm = scalar::portable::grad_mag_norm;
  return k;
}

}  // namespace

const ChannelKernels& scalar_channel_kernels(Arithmetic arithmetic) {
  // constexpr: both tables are constant-initialised (no code of this file's ISA runs before
  // its CPU check).
  static constexpr ChannelKernels reference = scalar_reference_table();
  static constexpr ChannelKernels portable = scalar_portable_table();
  return arithmetic == Arithmetic::kPortable ? portable : reference;
}

namespace {
const IsaTables<ChannelKernels>& tables(Arithmetic a) {
  static const IsaTables<ChannelKernels> reference{&scalar_channel_kernels(Arithmetic::kReference),
                                                   UBD_IF_SSE41(&sse41_channel_kernels(Arithmetic::kReference)),
                                                   UBD_IF_AVX2(&avx2_channel_kernels(Arithmetic::kReference)),
                                                   UBD_IF_NEON(&neon_channel_kernels(Arithmetic::kReference)),
                                                   UBD_IF_AVX512(&avx512_channel_kernels(Arithmetic::kReference))};
  static const IsaTables<ChannelKernels> portable{&scalar_channel_kernels(Arithmetic::kPortable),
                                                  UBD_IF_SSE41(&sse41_channel_kernels(Arithmetic::kPortable)),
                                                  UBD_IF_AVX2(&avx2_channel_kernels(Arithmetic::kPortable)),
                                                  UBD_IF_NEON(&neon_channel_kernels(Arithmetic::kPortable)),
                                                  UBD_IF_AVX512(&avx512_channel_kernels(Arithmetic::kPortable))};
  return a == Arithmetic::kPortable ? portable : reference;
}
}  // namespace

std::size_t conv_tri_scratch_floats(int width, int height) {
  return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

std::size_t resample_axis_capacity(int src_len, int dst_len) {
  return static_cast<std::size_t>(src_len) + 2u * static_cast<std::size_t>(dst_len) + 2u;
}

std::size_t resample_scratch_floats(const ResampleAxis& x, const ResampleAxis& y) {
  return static_cast<std::size_t>(y.src_len) * static_cast<std::size_t>(x.dst_len);
}

const ChannelKernels& channel_kernels_for(Isa isa, Arithmetic arithmetic) { return tables(arithmetic).for_isa(isa); }

const ChannelKernels& channel_kernels_for(Isa isa) { return channel_kernels_for(isa, Arithmetic::kReference); }

const ChannelKernels& channel_kernels(Arithmetic arithmetic) { return channel_kernels_for(active_isa(), arithmetic); }

void prepare_channel_kernels() {
  lbp_pattern_values();  // the vector LBP kernels' table (a function-local static)
  // The rcp/rsqrt tables and instruction checks, now rather than inside the first frame.
#ifdef UBD_HAVE_SSE41
  if (isa_available(Isa::Sse41)) (void)sse41::approx_state();
#endif
#ifdef UBD_HAVE_AVX2
  if (isa_available(Isa::Avx2)) (void)avx2::approx_state();
#endif
}

}  // namespace ubd
