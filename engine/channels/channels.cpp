// ChannelComputer: the toolbox's chnsCompute on one frame, in arena memory. This file checks
// configurations, sizes and lays out the working memory (BUFFERS in channels.h) and cuts the
// image into strips; channel_strip.cpp runs a strip through the stages, frame_conversion.cpp
// converts frames into the channel colour space.
#include "engine/channels/channels.h"

#include <algorithm>

#include "engine/channels/arena_layout.h"
#include "engine/channels/channel_buffers.h"
#include "simd/channel_kernels.h"

namespace ubd {
namespace {

using strip_geometry::has_gradients;

constexpr int kMaxShrink = 64;
constexpr int kMaxRadius = 64;
constexpr std::ptrdiff_t kRowAlignFloats = 16;  // 64-byte rows

std::ptrdiff_t aligned_stride(int width) {
  return (static_cast<std::ptrdiff_t>(width) + kRowAlignFloats - 1) / kRowAlignFloats * kRowAlignFloats;
}

// `planes` planes of `window` rows of `stride` floats.
void carve_rolling(RollingRows* r, int planes, std::ptrdiff_t stride, int window, Arena& arena) {
  r->planes = planes;
  r->stride = stride;
  r->capacity = window;
  const std::size_t plane = static_cast<std::size_t>(stride) * static_cast<std::size_t>(window);
  for (int i = 0; i < planes; ++i) r->plane[i] = arena.allocate<float>(plane);
}

// Room for `rows` rows of `planes` planes of `stride` floats (none for no rows).
void carve_stash(RowStash* s, int rows, int planes, std::ptrdiff_t stride, Arena& arena) {
  s->rows = rows;
  s->planes = planes;
  const std::size_t floats = static_cast<std::size_t>(rows) * static_cast<std::size_t>(planes) *
                             static_cast<std::size_t>(stride);
  if (rows > 0) s->data = arena.allocate<float>(floats);
}

}  // namespace

// Runs on a measuring arena (sizes) and on the real one (pointers): one code path for both.
void ChannelComputer::lay_out(const ChannelConfig& c, int max_w, int max_h, Input input, Arena& arena, Buffers* b) {
  b->stride = aligned_stride(max_w);
  const std::size_t frame_plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(max_h);
  if (input == Input::kFrames) {
    for (int i = 0; i < c.color_channels(); ++i) b->colour[i] = arena.allocate<float>(frame_plane);
    if (needs_gray_plane(c)) b->gray = arena.allocate<float>(frame_plane);
  }
  // Window planes: the most rows any stage of one strip holds (the pre-smoothing's).
  const int window = strip_window_rows(c, max_h);
  b->window_rows = window;
  const int smoothed = c.pre_smooth_radius > 0 ? strip_geometry::smoothed_planes(c) : 0;
  if (smoothed > 0) {
    carve_rolling(&b->smooth, smoothed, b->stride, window, arena);
    carve_stash(&b->smooth_stash, c.pre_smooth_radius, smoothed, b->stride, arena);
  }
  if (has_gradients(c)) {
    carve_rolling(&b->grad, c.orient_bins > 0 ? 2 : 1, b->stride, window, arena);
    carve_stash(&b->raw_mag, c.norm_radius, 1, b->stride, arena);
  }
  // The normalisation is done with its plane before the LBP runs, which then reuses it.
  // (Decided on the configuration, not on the pointer: a measuring arena hands out nulls.)
  const std::size_t strip_plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(window);
  const bool has_norm_plane = has_gradients(c) && c.norm_radius > 0;
  if (has_norm_plane) b->norm = arena.allocate<float>(strip_plane);
  if (c.lbp) b->lbp = has_norm_plane ? b->norm : arena.allocate<float>(strip_plane);
  b->scratch = arena.allocate<float>(conv_tri_scratch_floats(max_w, window));
  const std::size_t cells = static_cast<std::size_t>(max_w / c.shrink) * static_cast<std::size_t>(max_h / c.shrink);
  b->out = arena.allocate<float>(cells * static_cast<std::size_t>(c.channel_count()));
}

bool ChannelComputer::needs_gray_plane(const ChannelConfig& c) {
  return c.color != ColorMode::kGray && (c.lbp || (c.color == ColorMode::kNone && has_gradients(c)));
}

Status ChannelComputer::check_config(const ChannelConfig& c) {
  if (c.shrink < 1 || c.shrink > kMaxShrink) return Status::kBadConfig;
  if (c.pre_smooth_radius < 0 || c.pre_smooth_radius > kMaxRadius) return Status::kBadConfig;
  if (c.norm_radius < 0 || c.norm_radius > kMaxRadius) return Status::kBadConfig;
  if (c.post_smooth_radius < 0 || c.post_smooth_radius > kMaxRadius) return Status::kBadConfig;
  if (c.orient_bins < 0 || c.orient_bins > ChannelConfig::kMaxOrientBins) return Status::kBadConfig;
  if (!(c.norm_const > 0)) return Status::kBadConfig;
  if (c.color != ColorMode::kNone && c.color != ColorMode::kLuv && c.color != ColorMode::kGray)
    return Status::kBadConfig;
  if (c.channel_count() < 1 || c.channel_count() > ChannelConfig::kMaxChannels) return Status::kBadConfig;
  if (c.arithmetic != Arithmetic::kPortable && c.arithmetic != Arithmetic::kReference) return Status::kBadConfig;
  return Status::kOk;
}

std::size_t ChannelComputer::arena_bytes(const ChannelConfig& config, int max_width, int max_height) {
  return arena_bytes(config, max_width, max_height, Input::kFrames);
}

std::size_t ChannelComputer::arena_bytes(const ChannelConfig& config, int max_width, int max_height, Input input) {
  const std::size_t bytes = layout_bytes(config, max_width, max_height, input);
  const std::size_t total = Arena::with_alignment_slack(bytes);
  return bytes == 0 || total == Arena::kImpossible ? 0 : total;
}

std::size_t ChannelComputer::layout_bytes(const ChannelConfig& config, int max_width, int max_height, Input input) {
  if (check_config(config) != Status::kOk || !frame_size_supported(max_width, max_height)) return 0;
  return measure_layout<Buffers>(
      [&](Arena& measuring, Buffers* b) { lay_out(config, max_width, max_height, input, measuring, b); });
}

Status ChannelComputer::init(const ChannelConfig& config, int max_width, int max_height, Arena& arena) {
  return init(config, max_width, max_height, arena, Input::kFrames);
}

Status ChannelComputer::init(const ChannelConfig& config, int max_width, int max_height, Arena& arena, Input input) {
  ready_ = false;
  if (const Status s = check_config(config); s != Status::kOk) return s;
  if (!frame_size_supported(max_width, max_height)) return Status::kBadImageSize;
  if (arena.measuring()) return Status::kNullPointer;
  prepare_channel_kernels();
  Buffers* b = place_layout<Buffers>(
      arena, [&](Arena& into, Buffers* fresh) { lay_out(config, max_width, max_height, input, into, fresh); });
  if (b == nullptr) return Status::kArenaTooSmall;
  buffers_ = b;
  config_ = config;
  bound_ = FrameBound{max_width, max_height};
  input_ = input;
  ready_ = true;
  return Status::kOk;
}

Status ChannelComputer::compute(const ImageView& frame, ChannelPlanes* out) {
  if (!ready_ || input_ != Input::kFrames) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  if (const Status s = validate(frame); s != Status::kOk) return s;
  if (!bound_.admits(frame.width, frame.height)) return Status::kFrameTooLarge;
  if (frame.width < config_.shrink || frame.height < config_.shrink) return Status::kFrameTooSmall;
  Buffers& b = *buffers_;
  // chnsCompute crops to multiples of shrink before converting (which decides the LUV path).
  ImageView cropped = frame;
  cropped.width -= frame.width % config_.shrink;
  cropped.height -= frame.height % config_.shrink;
  FrameRows source(cropped, config_, b.colour, b.gray, b.stride);
  return compute_rows(source, cropped.width, cropped.height, out);
}

namespace {
// A whole converted image as a row source: every request is a view into it.
class WholeImageRows final : public ConvertedRows {
 public:
  explicit WholeImageRows(const ConvertedImage& image) : image_(image) {}
  bool rows(int begin, int /*end*/, ConvertedImage* out) override {
    *out = image_;
    const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(begin) * image_.stride;
    for (int i = 0; i < 3; ++i)
      if (out->colour[i] != nullptr) out->colour[i] += offset;
    if (out->gray != nullptr) out->gray += offset;
    return true;
  }

 private:
  ConvertedImage image_;
};
}  // namespace

// The planes the configuration reads are there, the stride covers the width.
Status ChannelComputer::check_source(const ConvertedImage& image) const {
  const ChannelConfig& c = config_;
  for (int i = 0; i < c.color_channels(); ++i)
    if (image.colour[i] == nullptr) return Status::kNullPointer;
  const float* gray = c.color == ColorMode::kGray ? image.colour[0] : image.gray;
  if ((c.lbp || (c.color_channels() == 0 && has_gradients(c))) && gray == nullptr) return Status::kNullPointer;
  if (image.stride < image.width) return Status::kBadStride;
  return Status::kOk;
}

Status ChannelComputer::compute_converted(const ConvertedImage& image, ChannelPlanes* out) {
  if (!ready_) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  if (const Status s = check_source(image); s != Status::kOk) return s;
  if (image.width <= 0 || image.height <= 0) return Status::kBadImageSize;
  WholeImageRows source(image);
  return compute_rows(source, image.width, image.height, out);
}

int ChannelComputer::strip_window_rows() const { return buffers_ != nullptr ? buffers_->window_rows : 0; }

int ChannelComputer::strip_window_rows(const ChannelConfig& config, int max_height) {
  const int halo = strip_geometry::halos_of(config).colour;
  return std::min(max_height, strip_geometry::strip_rows(config) + 2 * std::max(halo, 1));
}

namespace {
// The aggregated channels of a width x height image (multiples of shrink), in `data`.
ChannelPlanes cell_planes(float* data, int width, int height, const ChannelConfig& c) {
  ChannelPlanes planes;
  planes.data = data;
  planes.width = width / c.shrink;
  planes.height = height / c.shrink;
  planes.channels = c.channel_count();
  planes.row_stride = planes.width;
  planes.channel_stride = static_cast<std::size_t>(planes.width) * static_cast<std::size_t>(planes.height);
  return planes;
}
}  // namespace

Status ChannelComputer::compute_rows(ConvertedRows& source, int width, int height, ChannelPlanes* out) {
  if (!ready_) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  const int shrink = config_.shrink;
  if (width <= 0 || height <= 0) return Status::kBadImageSize;
  if (!bound_.admits(width, height)) return Status::kFrameTooLarge;
  if (width < shrink || height < shrink) return Status::kFrameTooSmall;
  Buffers& b = *buffers_;
  ChannelPlanes planes = cell_planes(b.out, width - width % shrink, height - height % shrink, config_);
  b.smooth.reset();
  b.grad.reset();
  b.smooth_done = 0;
  b.grad_done = 0;
  // Strips of equal height (a multiple of shrink), so that the last one is not a sliver.
  const int strip_cap = std::min(strip_geometry::strip_rows(config_), planes.height * shrink);
  const int strip_count = (planes.height * shrink + strip_cap - 1) / strip_cap;
  const int strip_cells = (planes.height + strip_count - 1) / strip_count;
  for (int cy = 0; cy < planes.height; cy += strip_cells) {
    const int y0 = cy * shrink, y1 = std::min(planes.height, cy + strip_cells) * shrink;
    if (const Status s = compute_strip(source, planes, y0, y1); s != Status::kOk) return s;
  }
  *out = planes;
  return Status::kOk;
}

}  // namespace ubd
