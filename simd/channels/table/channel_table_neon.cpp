// The NEON channel kernel table: every entry has a NEON version (one file per kernel in
// this directory), each bit-exact with the scalar reference; parameters outside their
// vector paths (e.g. shrink != 4, > 4 bytes per pixel) fall back to scalar inside them.
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {

const ChannelKernels& neon_channel_kernels(Arithmetic arithmetic) {
  static const ChannelKernels table = {
      neon::luv,
      neon::gray,
      neon::conv_tri,
      neon::grad_mag,
      neon::grad_mag_band,
      neon::grad_mag_band_acos_index,
      neon::grad_mag_norm,
      neon::grad_hist,
      neon::grad_hist_acos_index,
      neon::lbp,
      neon::aggregate,
      neon::resample,
      neon::multiply,
      // No fused form: the composition of this ISA's resample and conv_tri, a template of
      // simd/resample/resample_smooth_composed.h instantiated here (no kernel file of its own).
      resample_smooth_composed<neon::resample, neon::conv_tri>,
  };
  // The same with the portable arithmetic's entries (simd/arithmetic.h); written out, not
  // copied at run time, so that both tables are constant-initialised (no code of this
  // file's ISA runs before its CPU check).
  static const ChannelKernels portable = {
      neon::portable::luv,
      neon::gray,
      neon::conv_tri,
      neon::portable::grad_mag,
      neon::portable::grad_mag_band,
      neon::portable::grad_mag_band_acos_index,
      neon::portable::grad_mag_norm,
      neon::grad_hist,
      neon::grad_hist_acos_index,
      neon::lbp,
      neon::aggregate,
      neon::resample,
      neon::multiply,
      // No fused form: the composition of this ISA's resample and conv_tri, a template of
      // simd/resample/resample_smooth_composed.h instantiated here (no kernel file of its own).
      resample_smooth_composed<neon::resample, neon::conv_tri>,
  };
  return arithmetic == Arithmetic::kPortable ? portable : table;
}

}  // namespace ubd
