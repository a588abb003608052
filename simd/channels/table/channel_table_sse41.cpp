// The SSE4.1 channel kernel table: every entry has an SSE4.1 version (one file per kernel in
// this directory), each bit-exact with the scalar reference; parameters outside their
// vector paths (e.g. shrink != 4, > 4 bytes per pixel) fall back to scalar inside them.
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/table/channel_kernel_tables.h"
#include "simd/resample/resample_smooth_composed.h"

namespace ubd {

const ChannelKernels& sse41_channel_kernels(Arithmetic arithmetic) {
  static const ChannelKernels table = {
      sse41::luv,
      sse41::gray,
      sse41::conv_tri,
      sse41::grad_mag,
      sse41::grad_mag_band,
      sse41::grad_mag_band_acos_index,
      sse41::grad_mag_norm,
      sse41::grad_hist,
      sse41::grad_hist_acos_index,
      sse41::lbp,
      sse41::aggregate,
      sse41::resample,
      sse41::multiply,
      // No fused form: the composition of this ISA's resample and conv_tri, a template of
      // simd/resample/resample_smooth_composed.h instantiated here (no kernel file of its own).
      resample_smooth_composed<sse41::resample, sse41::conv_tri>,
  };
  // The same with the portable arithmetic's entries (simd/arithmetic.h); written out, not
  // copied at run time, so that both tables are constant-initialised (no code of this
  // file's ISA runs before its CPU check).
  static const ChannelKernels portable = {
      sse41::portable::luv,
      sse41::gray,
      sse41::conv_tri,
      sse41::portable::grad_mag,
      sse41::portable::grad_mag_band,
      sse41::portable::grad_mag_band_acos_index,
      sse41::portable::grad_mag_norm,
      sse41::grad_hist,
      sse41::grad_hist_acos_index,
      sse41::lbp,
      sse41::aggregate,
      sse41::resample,
      sse41::multiply,
      // No fused form: the composition of this ISA's resample and conv_tri, a template of
      // simd/resample/resample_smooth_composed.h instantiated here (no kernel file of its own).
      resample_smooth_composed<sse41::resample, sse41::conv_tri>,
  };
  return arithmetic == Arithmetic::kPortable ? portable : table;
}

}  // namespace ubd
