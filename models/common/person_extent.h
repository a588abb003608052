// Where the person lies in a tight pedestrian crop, measured per crop so that the person
// boxes of crops from other data sets (VIPeR, PETA) rest on the data, not on a description.
// Background model: the colours of the crop's outermost columns (the person rarely touches
// both sides); a pixel is foreground when its CIELab colour is far from every border colour
// of nearby rows. The head top is the first row whose central half is mostly foreground, the
// feet the last row with foreground in the central 60%, the width the torso's foreground
// column span. Crude per crop (clothes the colour of the background, shadows), used through
// per-set medians and checked on overlays.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace ubd::common {

struct PersonExtent {
  bool found = false;
  double top = 0, bottom = 0;  // rows, continuous (bottom exclusive)
  double left = 0, right = 0;  // torso columns, continuous
};

// `bgr`: 8-bit, 3 channels. `fg_row_profile` (optional) receives, per row, the foreground
// fraction of the central half.
PersonExtent measure_person_extent(const cv::Mat& bgr, std::vector<double>* fg_row_profile = nullptr);

}  // namespace ubd::common
