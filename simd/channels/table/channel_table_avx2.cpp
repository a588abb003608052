// The AVX2 channel kernel table: every entry has an AVX2 version (one file per kernel in
// this directory), each bit-exact with the scalar reference; parameters outside their
// vector paths (e.g. shrink != 4, > 4 bytes per pixel) fall back to scalar inside them.
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/table/channel_kernel_tables.h"

namespace ubd {

const ChannelKernels& avx2_channel_kernels(Arithmetic arithmetic) {
  static const ChannelKernels table = {
      avx2::luv,
      avx2::gray,
      avx2::conv_tri,
      avx2::grad_mag,
      avx2::grad_mag_band,
      avx2::grad_mag_band_acos_index,
      avx2::grad_mag_norm,
      avx2::grad_hist,
      avx2::grad_hist_acos_index,
      avx2::lbp,
      avx2::aggregate,
      avx2::resample,
      avx2::multiply,
      avx2::resample_smooth,
  };
  // The same with the portable arithmetic's entries (simd/arithmetic.h); written out, not
  // copied at run time, so that both tables are constant-initialised (no code of this
  // file's ISA runs before its CPU check).
  static const ChannelKernels portable = {
      avx2::portable::luv,
      avx2::gray,
      avx2::conv_tri,
      avx2::portable::grad_mag,
      avx2::portable::grad_mag_band,
      avx2::portable::grad_mag_band_acos_index,
      avx2::portable::grad_mag_norm,
      avx2::grad_hist,
      avx2::grad_hist_acos_index,
      avx2::lbp,
      avx2::aggregate,
      avx2::resample,
      avx2::multiply,
      avx2::resample_smooth,
  };
  return arithmetic == Arithmetic::kPortable ? portable : table;
}

}  // namespace ubd
