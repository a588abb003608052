// The sse41 channel kernel table. Entries still pointing at scalar:: have no sse41
// version yet; replacing one is a one-line change here plus a file per kernel.
#include "simd/channel_kernel_tables.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd {

const ChannelKernels& sse41_channel_kernels() {
  static const ChannelKernels table = {
      scalar::luv,       scalar::gray,      scalar::conv_tri,  scalar::grad_mag,
      scalar::grad_mag_norm, scalar::grad_hist, scalar::lbp,   scalar::aggregate,
      scalar::resample,  scalar::multiply,
  };
  return table;
}

}  // namespace ubd
