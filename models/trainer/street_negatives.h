// Street negatives: frames with person masks (CamVid layout, shared/data/camvid):
// DIR/frames/<stem>.<ext> and DIR/person_masks/<stem>.png, the mask white where a person
// (pedestrian or cyclist) is. Windows are used as negatives only where their padded window
// is clear of the mask dilated by a margin (a mask covers the visible body, not a box around
// it, and a person in the window's context is not a clean negative either).
//
// The dilated mask is kept at cell resolution (kMaskCell px, any person pixel marks its
// cell) as a summed-area table, so a window test is four lookups; the cell rounding makes
// the test a little stricter than the pixel margin, never looser.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/box.h"

namespace ubd::train {

constexpr int kMaskCell = 4;

class StreetMasks {
 public:
  // Lists DIR/frames (at most `limit` frames, 0 = all) and loads every frame's mask. Fails,
  // naming the file, on a frame without its mask, an unreadable mask or a mask whose size
  // differs from its frame's, and on an empty frame folder.
  bool load(const std::string& dir, int limit, int margin, std::vector<std::string>* frames, std::string* error);
  // True when the box (image pixels of frame i) lies clear of the dilated mask.
  bool clear(std::size_t frame, const Box& b) const;
  std::size_t size() const { return masks_.size(); }

 private:
  struct Mask {
    int cols = 0, rows = 0;               // cells
    std::vector<std::uint32_t> integral;  // (rows + 1) x (cols + 1)
  };
  std::vector<Mask> masks_;
};

}  // namespace ubd::train
