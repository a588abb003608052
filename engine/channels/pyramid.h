// Fast feature pyramid (the toolbox's chnsPyramid): channels computed exactly once per
// octave, the scales in between approximated by resampling with a power-law correction,
// every level post-smoothed and padded. DESIGN.md section 3.
#pragma once

#include <cstddef>

#include "engine/channels/channel_config.h"
#include "engine/channels/channel_planes.h"
#include "engine/channels/frame_bound.h"
#include "engine/core/image_view.h"
#include "engine/core/status.h"
#include "engine/core/worker_pool.h"
#include "platform/arena.h"

namespace ubd {

class FrameRows;

struct PyramidConfig {
  int per_octave = 8;  // scales per octave
  int octave_up = 0;   // octaves above the original resolution
  int approx = 7;      // approximated scales between two exact ones
  float lambda_color = 0.0f;
  float lambda_magnitude = 0.11579f;
  float lambda_histogram = 0.11579f;
  float lambda_lbp = 0.11579f;
  int pad_h = 16;   // padding in pixels above/below (replicate for colour, zero otherwise)
  int pad_w = 12;   // padding in pixels left/right
  int min_h = 100;  // smallest image (pixels) a level may have: the model's object size
  int min_w = 41;
  static constexpr int kMaxLevels = 64;
  // Most octaves above the frame: the 2^octave_up-times frame must stay within the channel
  // computer's size limits. Detector blobs are checked against this (cascade_model.cpp).
  static constexpr int kMaxOctaveUp = 2;
};

struct PyramidLevel {
  float scale = 1.0f;    // nominal scale
  float scale_h = 1.0f;  // per-axis scale: (rows at this scale, multiple of shrink) / rows
  float scale_w = 1.0f;
  bool exact = false;           // computed (true) or approximated (false)
  ConstChannelPlanes channels;  // padded, post-smoothed aggregated channels (the pyramid's: read only)
};

// USAGE
//   Pyramid pyr;
//   std::vector<std::uint8_t> buf(Pyramid::arena_bytes(chn_cfg, pyr_cfg, 640, 480));  // once
//   Arena arena(buf.data(), buf.size());
//   pyr.init(chn_cfg, pyr_cfg, 640, 480, arena);
//   pyr.compute(frame);                           // no heap allocation
//   for (int i = 0; i < pyr.level_count(); ++i) use(pyr.level(i));
// The level planes are read only (ConstChannelPlanes): while frames keep their size the
// pyramid writes their zero borders once and leaves them in place.
// Level i holds (rows + 2*pad_h/shrink) x (cols + 2*pad_w/shrink) cells per channel, rows =
// round(height * scale / shrink) (exact levels: the channels of the frame resampled to
// rows*shrink pixels), contiguous planes (row_stride = padded width, channel_stride = rows *
// row_stride). Computation follows chnsPyramid: the frame is converted once, each exact
// level's image is resampled from the converted frame (or, below scale 1/2, from the
// scale-1/2 image), approximated levels resample the nearest exact level's aggregated
// channels times (s / s_exact)^-lambda, then every level is triangle-smoothed and padded.
//
// BUFFERS (Pyramid::Buffers and Pyramid::Lane, pyramid.cpp), for frames up to W x H, shrink s:
//
//   frame --convert--> full [W x H]  --resample--> half [W/2+s x H/2+s] --resample--> small [same]
//   (uint8)            converted        (whole)      the scale-1/2 image   (whole)     images below 1/2
//                        |
//                        +--resample a strip at a time--> lane.rows [(W+s) x window rows]  (streamed
//                                                         images: scale 1 of odd sizes, octave_up)
//   image or strips --ChannelComputer (channels.h, strips of 64 rows)--> lane.channels: the exact
//   level's aggregated channels --conv_tri, or resample_smooth for an approximated level, + pad-->
//   pool: every level's padded channels, level after level (what level(i).channels shows)
//
// ALIASING with one lane: `small` lives in full's planes (written only once the base is the
// scale-1/2 image, when full is read no more); lane 0's rows live in half's planes (images are
// streamed only while half is not live). With two lanes, lane 0 keeps reading full while lane 1
// writes half and small: small and lane 0's rows get memory of their own; lane 1's rows still
// live in half's planes (lane 1 streams only while half is not live).
//
// SCHEDULE, one lane, for each exact level e in scale order:
//   e's image: the frame itself (converted as the channel computer's strips ask: FrameRows), or
//   resampled whole (half from full; small from half), or streamed from full into rows
//   -> its channels, strip by strip -> every level whose reference is e: approximated from them
//   (or post-smoothed, e itself) and padded.
// Two lanes (compute_in_lanes): 1. full converted, one band of rows per lane; 2. lane 0: the
// first exact level's channels | lane 1: the schedule above from the next exact level on;
// 3. the first exact level's own levels, level by level over both lanes.
//
// LANES: init(..., lanes = 2) sizes a second set of working buffers (a second channel computer
// and resampling scratch, and images that no longer share memory: +4.8 MB at 640x480), so
// that compute(frame, pool) can run the first exact level (the largest) and the rest of the
// pyramid at the same time on a caller's worker pool (worker_pool.h): the same levels, bit for
// bit, as on one thread. Without a pool, or with one lane, compute() runs on the calling thread.
class Pyramid {
 public:
  // Not copyable: a copy would share the arena blocks (a data race across threads).
  Pyramid() = default;
  Pyramid(const Pyramid&) = delete;
  Pyramid& operator=(const Pyramid&) = delete;

  // Most lanes the pyramid's work splits into (its first exact level, and the rest).
  static constexpr int kMaxLanes = 2;

  // 0 for a bad configuration, unsupported size or lanes outside [1, kMaxLanes].
  static std::size_t arena_bytes(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width,
                                 int max_height, int lanes = 1);

  // Errors: kBadConfig (channel or pyramid configuration, or more than kMaxLevels scales for
  // the maximum frame, or lanes outside [1, kMaxLanes]), kBadImageSize, kArenaTooSmall,
  // kNullPointer (a measuring arena).
  Status init(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width, int max_height, Arena& arena,
              int lanes = 1);
  // Errors: kNotInitialised, validate()'s codes, kFrameTooLarge (beyond the init size),
  // kFrameTooSmall (smaller than the model: no level), kInternalError (a bug: an init-time
  // buffer too small for a frame within the init size). On error level_count() is 0.
  // With a pool and two lanes, compute() calls pool.parallel_for with at most 2 tasks, three
  // times per frame, from the calling thread.
  Status compute(const ImageView& frame, const WorkerPool& pool = WorkerPool());
  // Checks a pyramid configuration; kOk or kBadConfig.
  static Status check_config(const ChannelConfig& channels, const PyramidConfig& pyramid);

  int level_count() const { return level_count_; }
  const PyramidLevel& level(int i) const { return levels_[i]; }
  const ChannelConfig& channel_config() const { return channel_config_; }
  const PyramidConfig& pyramid_config() const { return pyramid_config_; }

 private:
  ChannelConfig channel_config_;
  PyramidConfig pyramid_config_;
  PyramidLevel levels_[PyramidConfig::kMaxLevels];
  int level_count_ = 0;
  FrameBound bound_;
  bool ready_ = false;
  struct Buffers;
  struct Lane;           // pyramid.cpp: what one lane of work writes
  struct OctaveBase;     // pyramid.cpp: where the next exact level's image comes from
  struct Layout;         // pyramid.cpp: the parts of lay_out()
  class StreamedImage;   // pyramid.cpp: exact-level rows resampled on request
  class ImageResampler;  // pyramid.cpp: whole exact-level images, a strip at a time
  struct ExactImage;     // pyramid.cpp: the image an exact level's channels are computed on
  struct LaneRounds;     // pyramid.cpp: the three rounds of compute_in_lanes
  Buffers* buffers_ = nullptr;
  static void lay_out(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width, int max_height,
                      int lanes, Arena& arena, Buffers* buffers);
  Status carve_levels(int height, int width, int level_count);
  Status compute_exact(Lane& lane, int e, int height, int width, OctaveBase* base, ChannelPlanes* exact);
  Status finish_level(Lane& lane, int i, int e, const ChannelPlanes& exact);
  Status compute_octaves(Lane& lane, int first, int height, int width, int level_count, OctaveBase* base);
  bool lanes_can_split(int level_count) const;
  Status compute_in_lanes(const ImageView& frame, int level_count, const WorkerPool& pool);
};

}  // namespace ubd
