// Scale list of the fast feature pyramid, in double precision as the toolbox computes it
// (chnsPyramid.m, getScales), so that the nudged scales and level sizes match it exactly.
#include "simd/lanes/fp_contract_off.h"  // first: Matlab's double arithmetic has no fused multiply-add
#include "engine/channels/pyramid_scales.h"

#include <algorithm>
#include <cmath>

namespace ubd {
namespace {

constexpr int kNudgeCandidates = 100;  // candidates 0, .01, ..., .99 across the nudge range
constexpr double kNudgeStep = 0.01;
constexpr double kNudgeHalfRange = 0.25;  // in units of shrink, around the rounded size
constexpr int kMinSizeInCells = 4;        // the toolbox raises minDs to at least 4 * shrink

// Matlab's round: halves away from zero.
double matlab_round(double v) { return std::round(v); }

// Distance of `pixels` from the nearest multiple of shrink.
double off_grid(double pixels, int shrink) { return std::fabs(pixels - matlab_round(pixels / shrink) * shrink); }

double nudge(double s, int small_side, int large_side, int shrink) {
  const double rounded = matlab_round(small_side * s / shrink) * shrink;
  const double s0 = (rounded - kNudgeHalfRange * shrink) / small_side;
  const double s1 = (rounded + kNudgeHalfRange * shrink) / small_side;
  double best = 0, best_err = 0;
  for (int i = 0; i < kNudgeCandidates; ++i) {
    const double candidate = (i * kNudgeStep) * (s1 - s0) + s0;
    const double err = std::max(off_grid(small_side * candidate, shrink), off_grid(large_side * candidate, shrink));
    if (i == 0 || err < best_err) {
      best = candidate;
      best_err = err;
    }
  }
  return best;
}

}  // namespace

int pyramid_nominal_scale_count(int height, int width, int shrink, const PyramidConfig& config) {
  if (height <= 0 || width <= 0 || shrink <= 0 || config.per_octave <= 0) return 0;
  const double min_h = std::max(config.min_h, kMinSizeInCells * shrink);
  const double min_w = std::max(config.min_w, kMinSizeInCells * shrink);
  const double ratio = std::min(height / min_h, width / min_w);
  const double n = std::floor(config.per_octave * (config.octave_up + std::log2(ratio)) + 1);
  return n < 1 ? 0 : static_cast<int>(std::min(n, 1e6));
}

int pyramid_scales(int height, int width, int shrink, const PyramidConfig& config, PyramidScale* out, int capacity) {
  const int nominal = pyramid_nominal_scale_count(height, width, shrink, config);
  const int small_side = std::min(height, width), large_side = std::max(height, width);
  int n = 0;
  for (int i = 0; i < nominal; ++i) {
    const double s = std::pow(2.0, -static_cast<double>(i) / config.per_octave + config.octave_up);
    const double nudged = nudge(s, small_side, large_side, shrink);
    if (n > 0 && out[n - 1].scale == nudged) continue;  // duplicate of the previous scale
    if (n == capacity) break;
    out[n].scale = nudged;
    out[n].scale_h = matlab_round(height * nudged / shrink) * shrink / height;
    out[n].scale_w = matlab_round(width * nudged / shrink) * shrink / width;
    ++n;
  }
  // Exact levels 0, approx+1, 2(approx+1), ...; the others take the nearest one, where the
  // toolbox splits the gap between exact levels r0 < r1 (1-based) at floor((r0 + r1) / 2).
  const int step = std::max(config.approx, 0) + 1;
  for (int i = 0; i < n; ++i) out[i].exact = i % step == 0;
  for (int i = 0; i < n; ++i) {
    const int below = i / step * step;  // exact level at or before i
    const int above = below + step;
    int ref = below;
    if (above < n) {
      const int split = ((below + 1) + (above + 1)) / 2;  // last 1-based level taking `below`
      if (i + 1 > split) ref = above;
    }
    out[i].reference = ref;
  }
  return n;
}

}  // namespace ubd
