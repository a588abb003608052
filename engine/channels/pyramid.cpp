// Fast feature pyramid (the toolbox's chnsPyramid), DESIGN.md section 3, in arena memory.
#include "engine/channels/pyramid.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "engine/channels/channels.h"
#include "engine/channels/level_padding.h"
#include "engine/channels/level_plan.h"
#include "engine/channels/pyramid_scales.h"
#include "simd/channel_kernels.h"

namespace ubd {
namespace {

constexpr int kMaxSourcePlanes = 4;  // up to 3 colour planes and the grey plane
constexpr int kMaxOctaveUp = 2;
// imResampleMex divides its ratio by (1 + 1e-6); the pyramid resamples through it.
constexpr float kToolboxResampleBias = static_cast<float>(1 + 1e-6);
constexpr std::ptrdiff_t kRowAlignFloats = 16;  // 64-byte rows

std::ptrdiff_t aligned_stride(int width) {
  return (static_cast<std::ptrdiff_t>(width) + kRowAlignFloats - 1) / kRowAlignFloats * kRowAlignFloats;
}

int round_cells(double pixels, int shrink) { return static_cast<int>(std::round(pixels / shrink)); }

// An image in the channel colour space: the colour planes, then the grey plane if any.
struct SourceImage {
  float* plane[kMaxSourcePlanes] = {nullptr, nullptr, nullptr, nullptr};
  int width = 0, height = 0;          // current size
  int max_width = 0, max_height = 0;  // capacity
  std::ptrdiff_t stride = 0;
};

// Cells of level i of the largest frame, with room for the nudging and rounding of any
// smaller frame (one cell of rounding, one of nudging).
int level_cells_bound(int pixels, int shrink, const PyramidConfig& p, int i) {
  const double s = std::pow(2.0, -static_cast<double>(i) / p.per_octave + p.octave_up);
  return static_cast<int>(std::floor((pixels * s + shrink) / shrink)) + 1;
}

// The upsampled octaves (octave_up) must fit the channel computer's limits too.
bool supported_size(const PyramidConfig& p, int max_w, int max_h) {
  if (!ChannelComputer::frame_size_supported(max_w, max_h)) return false;
  const long long up = 1LL << std::max(0, std::min(p.octave_up, kMaxOctaveUp));
  return ChannelComputer::frame_size_supported(static_cast<int>(max_w * up + 64), static_cast<int>(max_h * up + 64));
}

// Every nominal scale of the largest frame (so of any smaller one) must have a level.
bool level_count_supported(const ChannelConfig& c, const PyramidConfig& p, int max_w, int max_h) {
  return pyramid_nominal_scale_count(max_h, max_w, c.shrink, p) <= PyramidConfig::kMaxLevels;
}

float lambda_of(const PyramidConfig& p, ChannelKind kind) {
  switch (kind) {
    case ChannelKind::kColor: return p.lambda_color;
    case ChannelKind::kMagnitude: return p.lambda_magnitude;
    case ChannelKind::kHistogram: return p.lambda_histogram;
    case ChannelKind::kLbp: return p.lambda_lbp;
  }
  return 0;
}

// The axes and energy factors of an approximated level at `relative_scale` of its exact
// level, whose w x h cells it resamples to cols x rows.
bool plan_level(const PyramidConfig& p, int w, int h, int cols, int rows, double relative_scale, LevelPlan* plan) {
  float energy[LevelPlan::kKinds];
  for (int kind = 0; kind < LevelPlan::kKinds; ++kind) {
    // Power-law correction of the channel energy across scales (DESIGN.md section 3).
    const double lambda = lambda_of(p, static_cast<ChannelKind>(kind));
    energy[kind] = static_cast<float>(std::pow(relative_scale, -lambda)) / kToolboxResampleBias;
  }
  return plan->build(w, h, cols, rows, energy);
}

}  // namespace

struct Pyramid::Buffers {
  ChannelComputer channels;
  int colour_planes = 0;
  int gray_plane = -1;  // index of the grey plane in SourceImage::plane, -1 when none
  SourceImage full;     // the converted frame
  SourceImage half;     // the scale-1/2 image (resampled from `full`), base of the smaller octaves
  SourceImage small;    // exact-level images resampled from the scale-1/2 image
  // Every other resampled exact level (scale 1 of frames that are not multiples of shrink,
  // the upsampled octaves, all levels when approx = 0) is streamed: the channel computer
  // asks for a strip of rows, resampled from `full` into `rows`, one strip at a time.
  SourceImage rows;     // window_rows rows of a streamed image
  int stream_max_w = 0, stream_max_h = 0;  // largest streamed image
  int window_rows = 0;
  int* sub_begin = nullptr;  // the row taps of one strip, rebased to the strip's first input row
  int* sub_index = nullptr;
  int axis_capacity = 0;
  int* x_begin = nullptr;
  int* x_index = nullptr;
  float* x_weight = nullptr;
  int* y_begin = nullptr;
  int* y_index = nullptr;
  float* y_weight = nullptr;
  float* resample_scratch = nullptr;
  std::size_t resample_scratch_floats = 0;
  float* smooth_scratch = nullptr;
  std::size_t level0_cells = 0;  // cells of the largest level (the smoothing scratch's size)
  float* pool = nullptr;    // every level's padded channels
  std::size_t pool_floats = 0;
  PyramidScale scales[PyramidConfig::kMaxLevels];
  // The plan of the last frame size, reused while frames keep that size: its scale list,
  // each approximated level's axes and factors (level_plan.h), and whether the zero
  // borders of its levels are already in the pool (nothing else writes there, so they
  // survive from frame to frame; the replicated colour borders are rewritten every frame).
  int planned_w = 0, planned_h = 0, planned_levels = 0;
  bool zero_borders_written = false;
  LevelPlan plans[PyramidConfig::kMaxLevels];
  ChannelPlanes level_planes[PyramidConfig::kMaxLevels];  // what levels_[i].channels shows read only
};

Status Pyramid::check_config(const ChannelConfig& c, const PyramidConfig& p) {
  if (ChannelComputer::check_config(c) != Status::kOk) return Status::kBadConfig;
  if (p.per_octave < 1 || p.per_octave > PyramidConfig::kMaxLevels) return Status::kBadConfig;
  if (p.octave_up < 0 || p.octave_up > kMaxOctaveUp) return Status::kBadConfig;
  if (p.approx < 0 || p.pad_h < 0 || p.pad_w < 0 || p.min_h < 1 || p.min_w < 1) return Status::kBadConfig;
  return Status::kOk;
}

void Pyramid::lay_out(const ChannelConfig& c, const PyramidConfig& p, int max_w, int max_h, Arena& arena,
                      Buffers* b) {
  const int up = 1 << p.octave_up;
  const int shrink = c.shrink;
  b->colour_planes = c.color_channels();
  b->gray_plane = ChannelComputer::needs_gray_plane(c) ? b->colour_planes : -1;
  const int planes = b->colour_planes + (b->gray_plane >= 0 ? 1 : 0);
  auto carve = [&](SourceImage* img, int w, int h) {
    img->max_width = w;
    img->max_height = h;
    img->stride = aligned_stride(w);
    for (int i = 0; i < planes; ++i)
      img->plane[i] = arena.allocate<float>(static_cast<std::size_t>(img->stride) * static_cast<std::size_t>(h));
  };
  // Exact levels are rounded to multiples of shrink, which may exceed the frame a little.
  const int big_w = max_w * up + shrink, big_h = max_h * up + shrink;
  carve(&b->full, max_w, max_h);
  carve(&b->half, max_w / 2 + shrink, max_h / 2 + shrink);
  // `small` is written only once the base has moved to the scale-1/2 image, when the
  // converted frame is read no more: it lives in the frame's planes when it fits there.
  const int small_w = max_w / 2 + shrink, small_h = max_h / 2 + shrink;
  const std::size_t small_floats = static_cast<std::size_t>(aligned_stride(small_w)) * static_cast<std::size_t>(small_h);
  if (small_floats <= static_cast<std::size_t>(b->full.stride) * static_cast<std::size_t>(max_h)) {
    b->small.max_width = small_w;
    b->small.max_height = small_h;
    b->small.stride = aligned_stride(small_w);
    for (int i = 0; i < planes; ++i) b->small.plane[i] = b->full.plane[i];
  } else {
    carve(&b->small, small_w, small_h);
  }
  b->stream_max_w = big_w;
  b->stream_max_h = big_h;
  b->window_rows = ChannelComputer::strip_window_rows(c, big_h);
  // Images are streamed only while the scale-1/2 image is not live (before it is made, and
  // after it when it is not the base): the strip lives in its planes when it fits there.
  const std::size_t rows_floats = static_cast<std::size_t>(aligned_stride(big_w)) * static_cast<std::size_t>(b->window_rows);
  if (rows_floats <= static_cast<std::size_t>(b->half.stride) * static_cast<std::size_t>(b->half.max_height)) {
    b->rows.max_width = big_w;
    b->rows.max_height = b->window_rows;
    b->rows.stride = aligned_stride(big_w);
    for (int i = 0; i < planes; ++i) b->rows.plane[i] = b->half.plane[i];
  } else {
    carve(&b->rows, big_w, b->window_rows);
  }

  const int longest = std::max(big_w, big_h);
  b->axis_capacity = static_cast<int>(resample_axis_capacity(longest, longest));
  b->x_begin = arena.allocate<int>(static_cast<std::size_t>(longest) + 1);
  b->y_begin = arena.allocate<int>(static_cast<std::size_t>(longest) + 1);
  b->x_index = arena.allocate<int>(static_cast<std::size_t>(b->axis_capacity));
  b->y_index = arena.allocate<int>(static_cast<std::size_t>(b->axis_capacity));
  b->x_weight = arena.allocate<float>(static_cast<std::size_t>(b->axis_capacity));
  b->y_weight = arena.allocate<float>(static_cast<std::size_t>(b->axis_capacity));
  b->sub_begin = arena.allocate<int>(static_cast<std::size_t>(b->window_rows) + 1);
  b->sub_index = arena.allocate<int>(static_cast<std::size_t>(b->axis_capacity));

  const int levels = std::min(pyramid_nominal_scale_count(max_h, max_w, shrink, p), PyramidConfig::kMaxLevels);
  const int pad_h = round_cells(p.pad_h, shrink), pad_w = round_cells(p.pad_w, shrink);
  b->level0_cells = static_cast<std::size_t>(level_cells_bound(max_w, shrink, p, 0)) *
                     static_cast<std::size_t>(level_cells_bound(max_h, shrink, p, 0));
  b->smooth_scratch = arena.allocate<float>(b->level0_cells);
  // Resampling scratch (the row-resampled intermediate): a strip of an image resample reads
  // at most about 2 input rows per output row below scale 1 (where its rows are at most as
  // wide as the frame's) and fewer above; the approximations need their exact level's cells.
  b->resample_scratch_floats = std::max(b->level0_cells, static_cast<std::size_t>(2 * b->window_rows + 4) *
                                                              static_cast<std::size_t>(big_w));
  b->resample_scratch = arena.allocate<float>(b->resample_scratch_floats);
  // Room for the axes of every level (exact ones never use theirs: kept simple so that no
  // rule of pyramid_scales() is repeated here), from at most level 0's cells.
  const int src_w = level_cells_bound(max_w, shrink, p, 0), src_h = level_cells_bound(max_h, shrink, p, 0);
  for (int i = 0; i < levels; ++i)
    b->plans[i].carve(src_w, src_h, level_cells_bound(max_w, shrink, p, i), level_cells_bound(max_h, shrink, p, i),
                      arena);
  b->pool_floats = 0;
  for (int i = 0; i < levels; ++i) {
    const std::size_t rows = static_cast<std::size_t>(level_cells_bound(max_h, shrink, p, i) + 2 * pad_h);
    const std::size_t cols = static_cast<std::size_t>(level_cells_bound(max_w, shrink, p, i) + 2 * pad_w);
    b->pool_floats += rows * cols * static_cast<std::size_t>(c.channel_count());
  }
  b->pool = arena.allocate<float>(b->pool_floats);
  b->channels.init(c, big_w, big_h, arena, ChannelComputer::Input::kConvertedOnly);
}

std::size_t Pyramid::arena_bytes(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width,
                                 int max_height) {
  if (check_config(channels, pyramid) != Status::kOk || !supported_size(pyramid, max_width, max_height) ||
      !level_count_supported(channels, pyramid, max_width, max_height))
    return 0;
  Arena measuring;
  measuring.allocate<Buffers>(1);
  Buffers layout;
  lay_out(channels, pyramid, max_width, max_height, measuring, &layout);
  // The nested ChannelComputer::init() refuses a measuring arena, so add its bytes here.
  const int up = 1 << pyramid.octave_up;
  const std::size_t nested = ChannelComputer::layout_bytes(channels, max_width * up + channels.shrink,
                                                           max_height * up + channels.shrink,
                                                           ChannelComputer::Input::kConvertedOnly);
  const std::size_t total = Arena::with_alignment_slack(Arena::add(measuring.used(), nested));
  return total == Arena::kImpossible ? 0 : total;
}

Status Pyramid::init(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width, int max_height,
                     Arena& arena) {
  ready_ = false;
  level_count_ = 0;
  if (const Status s = check_config(channels, pyramid); s != Status::kOk) return s;
  if (!supported_size(pyramid, max_width, max_height)) return Status::kBadImageSize;
  if (!level_count_supported(channels, pyramid, max_width, max_height)) return Status::kBadConfig;
  if (arena.measuring()) return Status::kNullPointer;
  void* slot = arena.allocate<Buffers>(1);
  if (slot == nullptr) return Status::kArenaTooSmall;
  Buffers* b = new (slot) Buffers();
  lay_out(channels, pyramid, max_width, max_height, arena, b);
  if (arena.exhausted()) return Status::kArenaTooSmall;
  buffers_ = b;
  channel_config_ = channels;
  pyramid_config_ = pyramid;
  max_width_ = max_width;
  max_height_ = max_height;
  ready_ = true;
  return Status::kOk;
}

Status Pyramid::compute(const ImageView& frame) {
  level_count_ = 0;
  if (!ready_) return Status::kNotInitialised;
  if (const Status s = validate(frame); s != Status::kOk) return s;
  if (frame.width > max_width_ || frame.height > max_height_) return Status::kFrameTooLarge;
  Buffers& b = *buffers_;
  if (frame.width != b.planned_w || frame.height != b.planned_h) {
    b.planned_w = b.planned_h = 0;
    b.zero_borders_written = false;
    for (LevelPlan& plan : b.plans) plan.forget();
    b.planned_levels = pyramid_scales(frame.height, frame.width, channel_config_.shrink, pyramid_config_, b.scales,
                                      PyramidConfig::kMaxLevels);
    if (b.planned_levels == 0) return Status::kFrameTooSmall;
    b.planned_w = frame.width;
    b.planned_h = frame.height;
  }
  const int n = b.planned_levels;
  float* colour[3] = {b.full.plane[0], b.full.plane[1], b.full.plane[2]};
  // Converted as the first exact level's strips ask for the rows (see compute_levels).
  FrameRows converting(frame, channel_config_, colour, b.gray_plane >= 0 ? b.full.plane[b.gray_plane] : nullptr,
                       b.full.stride);
  b.full.width = frame.width;
  b.full.height = frame.height;
  const Status s = compute_levels(frame.height, frame.width, n, converting);
  level_count_ = s == Status::kOk ? n : 0;
  b.zero_borders_written = s == Status::kOk;
  return s;
}

namespace {

// Output rows [begin, end) of every plane of `from` resampled by (ax, ay) into `to` (whose
// first row is row `begin`), through a copy of ay's taps for those rows rebased to the first
// input row they read: the kernel then sees a strip-sized source, and does the same
// arithmetic for each output element as on the whole plane. A strip whose row-resampled
// intermediate exceeds the scratch is done in smaller pieces; false when one row exceeds it.
bool resample_rows(const SourceImage& from, int planes, const ResampleAxis& ax, const ResampleAxis& ay, int begin,
                   int end, float* const* to, std::ptrdiff_t to_stride, int* sub_begin, int* sub_index,
                   float* scratch, std::size_t scratch_floats) {
  // resample is the same in both arithmetics' tables.
  const ChannelKernels& k = channel_kernels(Arithmetic::kPortable);
  const float ratio = 1.0f / kToolboxResampleBias;
  int piece = end - begin;
  for (int d0 = begin; d0 < end;) {
    const int d1 = std::min(end, d0 + piece);
    const int t0 = ay.begin[d0], t1 = ay.begin[d1];
    int r0 = ay.src_len, r1 = 0;
    for (int t = t0; t < t1; ++t) {
      r0 = std::min(r0, ay.index[t]);
      r1 = std::max(r1, ay.index[t] + 1);
    }
    if (r1 <= r0) return false;
    if (static_cast<std::size_t>(r1 - r0) * static_cast<std::size_t>(ax.dst_len) > scratch_floats) {
      if (piece == 1) return false;
      piece = (piece + 1) / 2;
      continue;
    }
    for (int d = d0; d <= d1; ++d) sub_begin[d - d0] = ay.begin[d] - t0;
    for (int t = t0; t < t1; ++t) sub_index[t - t0] = ay.index[t] - r0;
    ResampleAxis sub;
    sub.src_len = r1 - r0;
    sub.dst_len = d1 - d0;
    sub.begin = sub_begin;
    sub.index = sub_index;
    sub.weight = ay.weight + t0;
    for (int i = 0; i < planes; ++i)
      k.resample(from.plane[i] + static_cast<std::ptrdiff_t>(r0) * from.stride, from.stride,
                 to[i] + static_cast<std::ptrdiff_t>(d0 - begin) * to_stride, to_stride, ax, sub, ratio, scratch);
    d0 = d1;
  }
  return true;
}

}  // namespace

// Rows of an exact-level image resampled from `from` on request (ChannelComputer's strips).
class Pyramid::StreamedImage final : public ConvertedRows {
 public:
  StreamedImage(Buffers& b, const SourceImage& from, int planes, int w, int h) : b_(b), from_(from), planes_(planes) {
    build_resample_axis(from.width, w, b.x_begin, b.x_index, b.x_weight, &ax_);
    build_resample_axis(from.height, h, b.y_begin, b.y_index, b.y_weight, &ay_);
    width_ = w;
    height_ = h;
  }
  bool rows(int begin, int end, ConvertedImage* out) override {
    if (begin < 0 || end > height_ || end - begin > b_.rows.max_height) return false;
    if (!resample_rows(from_, planes_, ax_, ay_, begin, end, b_.rows.plane, b_.rows.stride, b_.sub_begin,
                       b_.sub_index, b_.resample_scratch, b_.resample_scratch_floats))
      return false;
    *out = ConvertedImage{};
    for (int i = 0; i < b_.colour_planes; ++i) out->colour[i] = b_.rows.plane[i];
    out->gray = b_.gray_plane >= 0 ? b_.rows.plane[b_.gray_plane] : nullptr;
    out->width = width_;
    out->height = height_;
    out->stride = b_.rows.stride;
    return true;
  }

 private:
  Buffers& b_;
  const SourceImage& from_;
  int planes_;
  int width_ = 0, height_ = 0;
  ResampleAxis ax_, ay_;
};

// Resamples every plane of `from` to w x h into `to` (ratio 1, as chnsPyramid does), a strip
// of rows at a time (bounded scratch).
class Pyramid::ImageResampler {
 public:
  static bool resample(Buffers& b, const SourceImage& from, SourceImage* to, int w, int h);
};

bool Pyramid::ImageResampler::resample(Buffers& b, const SourceImage& from, SourceImage* to, int w, int h) {
  const int planes = b.colour_planes + (b.gray_plane >= 0 ? 1 : 0);
  ResampleAxis ax, ay;
  build_resample_axis(from.width, w, b.x_begin, b.x_index, b.x_weight, &ax);
  build_resample_axis(from.height, h, b.y_begin, b.y_index, b.y_weight, &ay);
  for (int y = 0; y < h; y += b.window_rows) {
    float* to_rows[kMaxSourcePlanes] = {nullptr, nullptr, nullptr, nullptr};
    for (int i = 0; i < planes; ++i) to_rows[i] = to->plane[i] + static_cast<std::ptrdiff_t>(y) * to->stride;
    if (!resample_rows(from, planes, ax, ay, y, std::min(h, y + b.window_rows), to_rows, to->stride, b.sub_begin,
                       b.sub_index, b.resample_scratch, b.resample_scratch_floats))
      return false;
  }
  to->width = w;
  to->height = h;
  return true;
}

namespace {

// The interiors of an approximated level's channels: every channel of its exact level
// resampled by the level's axes and energy factors and post-smoothed, in one kernel call
// (the kernel plans its row pass once per call; check_config bounds the channels).
void approximate_level(const ChannelKernels& k, const ChannelConfig& c, const LevelPlan& plan,
                       const ChannelPlanes& exact, const ChannelPlanes& out, int pad_h, int pad_w,
                       float* resample_scratch, float* smooth_scratch) {
  const float* src[ChannelConfig::kMaxChannels];
  float* dst[ChannelConfig::kMaxChannels];
  float ratio[ChannelConfig::kMaxChannels];
  const int channels = c.channel_count();
  for (int i = 0; i < channels; ++i) {
    src[i] = exact.plane(i);
    dst[i] = out.plane(i) + static_cast<std::ptrdiff_t>(pad_h) * out.row_stride + pad_w;
    ratio[i] = plan.energy_ratio(channel_kind(c, i));
  }
  k.resample_smooth(src, exact.row_stride, dst, out.row_stride, channels, plan.x(), plan.y(), ratio,
                    c.post_smooth_radius, resample_scratch, smooth_scratch);
}

}  // namespace

// `frame` fills b.full: the first exact level, when it is the frame itself, converts it strip
// by strip; every other use of b.full comes after the rest is converted.
Status Pyramid::compute_levels(int height, int width, int n, FrameRows& frame) {
  Buffers& b = *buffers_;
  const ChannelConfig& c = channel_config_;
  const PyramidConfig& p = pyramid_config_;
  const ChannelKernels& k = channel_kernels(c.arithmetic);
  const int shrink = c.shrink;
  const int channels = c.channel_count();
  const int planes = b.colour_planes + (b.gray_plane >= 0 ? 1 : 0);
  const int pad_h = round_cells(p.pad_h, shrink), pad_w = round_cells(p.pad_w, shrink);

  // Storage of every level, carved from the pool in order.
  std::size_t used = 0;
  for (int i = 0; i < n; ++i) {
    const PyramidScale& sc = b.scales[i];
    PyramidLevel& lvl = levels_[i];
    lvl.scale = static_cast<float>(sc.scale);
    lvl.scale_h = static_cast<float>(sc.scale_h);
    lvl.scale_w = static_cast<float>(sc.scale_w);
    lvl.exact = sc.exact;
    const int rows = std::max(round_cells(height * sc.scale, shrink), 1);
    const int cols = std::max(round_cells(width * sc.scale, shrink), 1);
    ChannelPlanes& planes_i = b.level_planes[i];
    planes_i.width = cols + 2 * pad_w;
    planes_i.height = rows + 2 * pad_h;
    planes_i.channels = channels;
    planes_i.row_stride = planes_i.width;
    planes_i.channel_stride = static_cast<std::size_t>(planes_i.width) * static_cast<std::size_t>(planes_i.height);
    const std::size_t need = planes_i.channel_stride * static_cast<std::size_t>(channels);
    if (used + need > b.pool_floats || static_cast<std::size_t>(rows) * cols > b.level0_cells)
      return Status::kInternalError;  // cannot happen for frames within the init size
    planes_i.data = b.pool + used;
    lvl.channels = planes_i;
    used += need;
  }

  const SourceImage* base = &b.full;
  bool frame_pending = true;  // b.full not yet wholly converted
  for (int e = 0; e < n; ++e) {
    if (!b.scales[e].exact) continue;
    const double s = b.scales[e].scale;
    const int h1 = round_cells(height * s, shrink) * shrink, w1 = round_cells(width * s, shrink) * shrink;
    if (frame_pending && (h1 != height || w1 != width)) {
      frame.convert_rest();
      frame_pending = false;
    }
    const SourceImage* img = base;  // the level's image when held whole, null when streamed
    if (h1 != height || w1 != width) {
      if (w1 < 1 || h1 < 1) return Status::kInternalError;  // cannot happen: levels are >= 4 cells
      // The scale-1/2 image is kept whole (the smaller octaves are resampled from it), and so
      // are those smaller octaves' images (in `small`, memory the frame no longer needs);
      // the others are streamed from the frame.
      SourceImage* target = s == 0.5 ? &b.half : base == &b.half ? &b.small : nullptr;
      if (target != nullptr) {
        // Cannot happen for frames within the init size (lay_out sized both images for them).
        if (w1 > target->max_width || h1 > target->max_height) return Status::kInternalError;
        if (!ImageResampler::resample(b, *base, target, w1, h1)) return Status::kInternalError;
      } else if (w1 > b.stream_max_w || h1 > b.stream_max_h || base == &b.half) {
        return Status::kInternalError;  // cannot happen (nor streaming from the scale-1/2 image: see lay_out)
      }
      img = target;
    }
    // The toolbox resamples the scales below 1/2 from the scale-1/2 image.
    if (s == 0.5 && img != nullptr && (p.approx > 0 || p.per_octave == 1)) base = img;

    ChannelPlanes exact;
    if (img == &b.full && frame_pending) {
      if (const Status st = b.channels.compute_rows(frame, img->width, img->height, &exact); st != Status::kOk)
        return st;
      frame.convert_rest();  // the rows below the last multiple of shrink, for later resampling
      frame_pending = false;
    } else if (img != nullptr) {
      ConvertedImage converted;
      for (int i = 0; i < b.colour_planes; ++i) converted.colour[i] = img->plane[i];
      converted.gray = b.gray_plane >= 0 ? img->plane[b.gray_plane] : nullptr;
      converted.width = img->width;
      converted.height = img->height;
      converted.stride = img->stride;
      if (const Status st = b.channels.compute_converted(converted, &exact); st != Status::kOk) return st;
    } else {
      StreamedImage streamed(b, *base, planes, w1, h1);
      if (const Status st = b.channels.compute_rows(streamed, w1, h1, &exact); st != Status::kOk)
        // The streamed sizes were checked against lay_out's above: a size or source failure
        // here is a sizing bug, not the caller's frame.
        return st == Status::kFrameTooLarge ? Status::kInternalError : st;
    }

    for (int i = 0; i < n; ++i) {
      if (b.scales[i].reference != e) continue;
      ChannelPlanes& out = b.level_planes[i];
      const int rows = out.height - 2 * pad_h, cols = out.width - 2 * pad_w;
      const LevelPlan* plan = nullptr;
      if (i != e) {
        LevelPlan& kept = b.plans[i];
        if (!kept.ready() && !plan_level(p, exact.width, exact.height, cols, rows, b.scales[i].scale / s, &kept))
          return Status::kInternalError;  // cannot happen for frames within the init size (see lay_out)
        plan = &kept;
      }
      if (plan != nullptr)
        approximate_level(k, c, *plan, exact, out, pad_h, pad_w, b.resample_scratch, b.smooth_scratch);
      for (int ch = 0; ch < channels; ++ch) {
        float* interior = out.plane(ch) + static_cast<std::ptrdiff_t>(pad_h) * out.row_stride + pad_w;
        if (plan == nullptr)
          k.conv_tri(exact.plane(ch), exact.row_stride, interior, out.row_stride, cols, rows, c.post_smooth_radius,
                     b.smooth_scratch);
        const bool replicate = channel_kind(c, ch) == ChannelKind::kColor;
        if (replicate || !b.zero_borders_written) pad_plane(out.plane(ch), out.row_stride, rows, cols, pad_h, pad_w, replicate);
      }
    }
  }
  return Status::kOk;
}

}  // namespace ubd
