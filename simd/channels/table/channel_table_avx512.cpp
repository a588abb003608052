// The AVX-512 channel kernel table: the AVX2 kernels, with the AVX-512 ones where they were
// measured faster (channel_kernels_avx512.h). Only function addresses: constant-initialised,
// so building the table runs no AVX-512 instruction on a CPU without it.
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/channels/table/channel_kernel_tables.h"

namespace ubd {

const ChannelKernels& avx512_channel_kernels(Arithmetic arithmetic) {
  static const ChannelKernels table = {
      avx512::luv,
      avx512::gray,
      avx512::conv_tri,
      avx512::grad_mag,
      avx512::grad_mag_band,
      avx512::grad_mag_band_acos_index,
      avx512::grad_mag_norm,
      avx512::grad_hist,
      avx512::grad_hist_acos_index,
      avx512::lbp,
      avx512::aggregate,
      avx512::resample,
      avx2::multiply,
      avx512::resample_smooth,
  };
  // The same with the portable arithmetic's entries (simd/arithmetic.h); written out, not
  // copied at run time, so that both tables are constant-initialised (no code of this
  // file's ISA runs before its CPU check).
  static const ChannelKernels portable = {
      avx512::portable::luv,
      avx512::gray,
      avx512::conv_tri,
      avx512::portable::grad_mag,
      avx512::portable::grad_mag_band,
      avx512::portable::grad_mag_band_acos_index,
      avx512::portable::grad_mag_norm,
      avx512::grad_hist,
      avx512::grad_hist_acos_index,
      avx512::lbp,
      avx512::aggregate,
      avx512::resample,
      avx2::multiply,
      avx512::resample_smooth,
  };
  return arithmetic == Arithmetic::kPortable ? portable : table;
}

}  // namespace ubd
