// The fast feature pyramid's scale list (the toolbox's chnsPyramid/getScales) and which
// levels are computed exactly and which are approximated from which exact level.
#pragma once

#include "engine/channels/pyramid.h"

namespace ubd {

struct PyramidScale {
  double scale = 1;    // nudged nominal scale
  double scale_h = 1;  // (rows at this scale, rounded to a multiple of shrink) / rows
  double scale_w = 1;
  bool exact = false;  // channels computed at this scale (else approximated)
  int reference = 0;   // the exact level this one is approximated from (itself when exact)
};

// Number of nominal scales 2^(-i/per_octave + octave_up) before nudging and de-duplication:
// floor(per_octave * (octave_up + log2(min(h / min_h, w / min_w))) + 1), at least 0. The
// minimum sizes are raised to 4 * shrink, as the toolbox does.
int pyramid_nominal_scale_count(int height, int width, int shrink, const PyramidConfig& config);

// Fills out[0 .. n) and returns n (<= capacity; 0 when the image is smaller than the model).
// Each scale is nudged within +-shrink/4 pixels of the smaller side so that both sides at
// that scale are as close as possible to multiples of shrink (first best of 100 candidates),
// consecutive duplicates are dropped, then every (approx+1)-th level from the first is exact
// and each other level refers to the nearest exact level (ties to the larger scale).
int pyramid_scales(int height, int width, int shrink, const PyramidConfig& config, PyramidScale* out, int capacity);

}  // namespace ubd
