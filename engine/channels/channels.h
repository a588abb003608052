// Aggregated channel features of one frame at one scale (the toolbox's chnsCompute).
//
// USAGE
//   ChannelComputer chn;
//   std::vector<std::uint8_t> buf(ChannelComputer::arena_bytes(cfg, 640, 480));  // once
//   Arena arena(buf.data(), buf.size());
//   chn.init(cfg, 640, 480, arena);
//   ChannelPlanes out; chn.compute(frame, &out);   // no heap allocation
// The output is cropped to a multiple of `shrink`, aggregated (mean over shrink x shrink
// blocks) and NOT post-smoothed (the pyramid does that, as the toolbox does).
#pragma once

#include <cstddef>

#include "engine/channels/channel_config.h"
#include "engine/channels/channel_planes.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "platform/arena.h"

namespace ubd {

class ChannelComputer {
 public:
  // Bytes of arena (alignment slack included) for frames up to max_width x max_height.
  static std::size_t arena_bytes(const ChannelConfig& config, int max_width, int max_height);

  Status init(const ChannelConfig& config, int max_width, int max_height, Arena& arena);
  Status compute(const ImageView& frame, ChannelPlanes* out);

  const ChannelConfig& config() const { return config_; }

 private:
  ChannelConfig config_;
  int max_width_ = 0;
  int max_height_ = 0;
  bool ready_ = false;
  // Working buffers carved from the arena by init(); see channels.cpp.
  struct Buffers;
  Buffers* buffers_ = nullptr;
};

}  // namespace ubd
