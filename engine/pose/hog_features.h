// The multi-level HOG baseline of Table 1: 9-bin histograms of oriented gradients over
// square cells of 8, 16 and 32 px on the 64x64 grey crop (64 + 16 + 4 cells) x 9 = 756 values.
//
// Gradients: central differences (one-sided at the border) of the grey image in [0, 1];
// unsigned orientation in [0, pi); bin k centred at (k + 0.5) * pi / 9, each pixel's
// magnitude split linearly between the two nearest bins (wrapping at pi). Each cell
// histogram is normalised h / sqrt(|h|^2 + (kHogEps * cell_area)^2), so cells of different
// sizes and contrasts weigh alike and flat cells stay near zero.
// Order: level (8, 16, 32 px), cell row, cell column, bin.
#pragma once

#include <cstdint>

namespace ubd {

constexpr float kHogEps = 0.01f;

// Scratch floats needed by compute_multilevel_hog (magnitude and orientation planes).
constexpr int kHogScratchFloats = 2 * 64 * 64;

// `grey` is the 64x64 crop; writes 756 floats to `out`; `scratch` holds kHogScratchFloats.
void compute_multilevel_hog(const std::uint8_t* grey, float* scratch, float* out);

}  // namespace ubd
