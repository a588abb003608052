// Which arithmetic the channel kernels use for their reciprocals and square roots (LUV's
// 1/(X + 15Y + 3Z), the gradient magnitude and its orientation cosine, the magnitude
// normalisation); every other kernel is the same in both.
//
//  - kReference (the default): the toolbox's approximate rcpps/rsqrtps, reproduced bit for
//    bit from the AMD CPU its golden outputs were made on (simd/channels/approx/reference_approx.cpp).
//    CPUs whose instructions differ (Intel's, ARM's) gather from tables.
//  - kPortable: correctly rounded IEEE division and square root, which every ISA has (ARMv7
//    NEON through its VFP unit), so scalar, SSE4.1, AVX2, AVX-512 and NEON give the same bits
//    on every CPU, with no tables. Not the default: the toolbox's approximations are only good
//    to ~4e-4 relative, and the magnitude normalisation M / (S + 0.005) amplifies that
//    difference in flat regions, so on test640x480 the magnitude and histogram channels
//    differ from the golden ones by up to 0.067 (L, U, V by 2.3e-4), and AcfInria's scores
//    on the golden images by up to 48% (boxes at IoU ~1): see tests/unit/detector_portable_test.cpp.
//
// A run-time choice of the channel computation (ChannelConfig::arithmetic), not part of a
// model: detector blobs do not store it.
#pragma once

#include <cstdint>

namespace ubd {

enum class Arithmetic : std::uint8_t { kReference = 0, kPortable = 1 };

const char* arithmetic_name(Arithmetic a);  // "portable", "reference"
// Parses arithmetic_name's strings; false (and *out unchanged) for anything else.
bool parse_arithmetic(const char* name, Arithmetic* out);

}  // namespace ubd
