// Fast feature pyramid (the toolbox's chnsPyramid): channels computed exactly once per
// octave, the scales in between approximated by resampling with a power-law correction,
// every level post-smoothed and padded. DESIGN.md section 3.
#pragma once

#include <cstddef>

#include "engine/channels/channel_config.h"
#include "engine/channels/channel_planes.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "platform/arena.h"

namespace ubd {

struct PyramidConfig {
  int per_octave = 8;     // scales per octave
  int octave_up = 0;      // octaves above the original resolution
  int approx = 7;         // approximated scales between two exact ones
  float lambda_color = 0.0f;
  float lambda_magnitude = 0.11579f;
  float lambda_histogram = 0.11579f;
  float lambda_lbp = 0.11579f;
  int pad_h = 16;         // padding in pixels above/below (replicate for colour, zero otherwise)
  int pad_w = 12;         // padding in pixels left/right
  int min_h = 100;        // smallest image (pixels) a level may have: the model's object size
  int min_w = 41;
  static constexpr int kMaxLevels = 64;
};

struct PyramidLevel {
  float scale = 1.0f;     // nominal scale
  float scale_h = 1.0f;   // per-axis scale: (rows at this scale, multiple of shrink) / rows
  float scale_w = 1.0f;
  bool exact = false;     // computed (true) or approximated (false)
  ChannelPlanes channels; // padded, post-smoothed aggregated channels
};

class Pyramid {
 public:
  static std::size_t arena_bytes(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width,
                                 int max_height);

  Status init(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width, int max_height,
              Arena& arena);
  Status compute(const ImageView& frame);

  int level_count() const { return level_count_; }
  const PyramidLevel& level(int i) const { return levels_[i]; }
  const ChannelConfig& channel_config() const { return channel_config_; }
  const PyramidConfig& pyramid_config() const { return pyramid_config_; }

 private:
  ChannelConfig channel_config_;
  PyramidConfig pyramid_config_;
  PyramidLevel levels_[PyramidConfig::kMaxLevels];
  int level_count_ = 0;
  bool ready_ = false;
  struct Buffers;
  Buffers* buffers_ = nullptr;
};

}  // namespace ubd
