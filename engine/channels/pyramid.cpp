// Fast feature pyramid (the toolbox's chnsPyramid), DESIGN.md section 3, in arena memory.
#include "engine/channels/pyramid.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "engine/channels/arena_layout.h"
#include "engine/channels/channels.h"
#include "engine/channels/level_padding.h"
#include "engine/channels/level_plan.h"
#include "engine/channels/pyramid_scales.h"
#include "simd/channel_kernels.h"

namespace ubd {
namespace {

constexpr int kMaxSourcePlanes = 4;  // up to 3 colour planes and the grey plane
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
  const long long up = 1LL << std::max(0, std::min(p.octave_up, PyramidConfig::kMaxOctaveUp));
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

// What one lane of work (the calling thread alone, or one task of the worker pool) writes:
// its exact-level channels, its streamed rows and every scratch buffer of resampling and
// smoothing. Lanes share only the frame's images and the level pool, and write disjoint parts.
struct Pyramid::Lane {
  ChannelComputer channels;  // the exact level's aggregated channels (kept until its levels are done)
  // Every other resampled exact level (scale 1 of frames that are not multiples of shrink,
  // the upsampled octaves, all levels when approx = 0) is streamed: the channel computer
  // asks for a strip of rows, resampled from `full` into `rows`, one strip at a time.
  SourceImage rows;          // window_rows rows of a streamed image
  int* sub_begin = nullptr;  // the row taps of one strip, rebased to the strip's first input row
  int* sub_index = nullptr;
  int* x_begin = nullptr;
  int* x_index = nullptr;
  float* x_weight = nullptr;
  int* y_begin = nullptr;
  int* y_index = nullptr;
  float* y_weight = nullptr;
  float* resample_scratch = nullptr;
  std::size_t resample_scratch_floats = 0;
  float* smooth_scratch = nullptr;
};

struct Pyramid::Buffers {
  int colour_planes = 0;
  int gray_plane = -1;                     // index of the grey plane in SourceImage::plane, -1 when none
  SourceImage full;                        // the converted frame
  SourceImage half;                        // the scale-1/2 image (resampled from `full`), base of the smaller octaves
  SourceImage small;                       // exact-level images resampled from the scale-1/2 image
  int stream_max_w = 0, stream_max_h = 0;  // largest streamed image
  int window_rows = 0;
  int axis_capacity = 0;
  std::size_t level0_cells = 0;  // cells of the largest level (the smoothing scratch's size)
  float* pool = nullptr;         // every level's padded channels
  std::size_t pool_floats = 0;
  // Lane 0 runs the first exact level (and, alone, everything); with two lanes, lane 1 runs
  // every other exact level and its levels meanwhile (see compute_in_lanes).
  Lane lanes[Pyramid::kMaxLanes];
  int lane_count = 1;
  PyramidScale scales[PyramidConfig::kMaxLevels];
  // The plan of the last frame size, reused while frames keep that size: its scale list,
  // each approximated level's axes and factors (level_plan.h), and whether the zero
  // borders of its levels are already in the pool (nothing else writes there, so they
  // survive from frame to frame; the replicated colour borders are rewritten every frame).
  int planned_w = 0, planned_h = 0, planned_levels = 0;
  bool zero_borders_written = false;
  LevelPlan plans[PyramidConfig::kMaxLevels];
  ChannelPlanes level_planes[PyramidConfig::kMaxLevels];  // what levels_[i].channels shows read only
  ChannelPlanes first_exact;  // the first exact level's channels while lanes finish its levels
};

// Where the next exact level's image comes from: `image` (the frame, then the scale-1/2
// image once made), and the frame's converter while some of its rows are not converted yet.
struct Pyramid::OctaveBase {
  const SourceImage* image = nullptr;
  FrameRows* pending_frame = nullptr;
};

Status Pyramid::check_config(const ChannelConfig& c, const PyramidConfig& p) {
  if (ChannelComputer::check_config(c) != Status::kOk) return Status::kBadConfig;
  if (p.per_octave < 1 || p.per_octave > PyramidConfig::kMaxLevels) return Status::kBadConfig;
  if (p.octave_up < 0 || p.octave_up > PyramidConfig::kMaxOctaveUp) return Status::kBadConfig;
  if (p.approx < 0 || p.pad_h < 0 || p.pad_w < 0 || p.min_h < 1 || p.min_w < 1) return Status::kBadConfig;
  return Status::kOk;
}

namespace {

// Room for an image of w x h in `planes` planes, or in `alias`'s planes (same count) when given.
void carve_image(Arena& arena, int planes, int w, int h, SourceImage* img, const SourceImage* alias = nullptr) {
  img->max_width = w;
  img->max_height = h;
  img->stride = aligned_stride(w);
  for (int i = 0; i < planes; ++i)
    img->plane[i] = alias != nullptr
                        ? alias->plane[i]
                        : arena.allocate<float>(static_cast<std::size_t>(img->stride) * static_cast<std::size_t>(h));
}

// Whether an image of w x h fits in `host`'s planes.
bool fits_in(const SourceImage& host, int w, int h) {
  return static_cast<std::size_t>(aligned_stride(w)) * static_cast<std::size_t>(h) <=
         static_cast<std::size_t>(host.stride) * static_cast<std::size_t>(host.max_height);
}

}  // namespace

// The parts of lay_out(), in the order they take the arena (see BUFFERS and ALIASING in pyramid.h).
struct Pyramid::Layout {
  // full, half and small.
  static void images(const ChannelConfig& c, int max_w, int max_h, Arena& arena, Buffers* b) {
    const int shrink = c.shrink;
    const int planes = b->colour_planes + (b->gray_plane >= 0 ? 1 : 0);
    carve_image(arena, planes, max_w, max_h, &b->full);
    carve_image(arena, planes, max_w / 2 + shrink, max_h / 2 + shrink, &b->half);
    // `small` is written only once the base has moved to the scale-1/2 image, when the
    // converted frame is read no more: it lives in the frame's planes when it fits there. With
    // two lanes, lane 0 still reads the frame meanwhile.
    const int small_w = max_w / 2 + shrink, small_h = max_h / 2 + shrink;
    const bool share = b->lane_count == 1 && fits_in(b->full, small_w, small_h);
    carve_image(arena, planes, small_w, small_h, &b->small, share ? &b->full : nullptr);
  }
  // Lane l's strip and scratch (its channel computer comes last, see lay_out).
  static void lane(int l, int big_w, int longest, Arena& arena, Buffers* b) {
    Lane& lane = b->lanes[l];
    const int planes = b->colour_planes + (b->gray_plane >= 0 ? 1 : 0);
    // Images are streamed only while the scale-1/2 image is not live (before it is made, and
    // after it when it is not the base): the strip lives in its planes when it fits there, in
    // the lane that makes that image (the last one).
    const bool share = l == b->lane_count - 1 && fits_in(b->half, big_w, b->window_rows);
    carve_image(arena, planes, big_w, b->window_rows, &lane.rows, share ? &b->half : nullptr);
    const std::size_t axis = static_cast<std::size_t>(b->axis_capacity);
    lane.x_begin = arena.allocate<int>(static_cast<std::size_t>(longest) + 1);
    lane.y_begin = arena.allocate<int>(static_cast<std::size_t>(longest) + 1);
    lane.x_index = arena.allocate<int>(axis);
    lane.y_index = arena.allocate<int>(axis);
    lane.x_weight = arena.allocate<float>(axis);
    lane.y_weight = arena.allocate<float>(axis);
    lane.sub_begin = arena.allocate<int>(static_cast<std::size_t>(b->window_rows) + 1);
    lane.sub_index = arena.allocate<int>(axis);
    lane.smooth_scratch = arena.allocate<float>(b->level0_cells);
    // Resampling scratch (the row-resampled intermediate): a strip of an image resample reads
    // at most about 2 input rows per output row below scale 1 (where its rows are at most as
    // wide as the frame's) and fewer above; the approximations need their exact level's cells.
    lane.resample_scratch_floats = std::max(
        b->level0_cells, static_cast<std::size_t>(2 * b->window_rows + 4) * static_cast<std::size_t>(big_w));
    lane.resample_scratch = arena.allocate<float>(lane.resample_scratch_floats);
  }
  // Every level's approximation plan and padded channels.
  static void levels(const ChannelConfig& c, const PyramidConfig& p, int max_w, int max_h, Arena& arena, Buffers* b) {
    const int shrink = c.shrink;
    const int levels = std::min(pyramid_nominal_scale_count(max_h, max_w, shrink, p), PyramidConfig::kMaxLevels);
    const int pad_h = round_cells(p.pad_h, shrink), pad_w = round_cells(p.pad_w, shrink);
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
  }
};

void Pyramid::lay_out(const ChannelConfig& c, const PyramidConfig& p, int max_w, int max_h, int lanes, Arena& arena,
                      Buffers* b) {
  const int up = 1 << p.octave_up;
  const int shrink = c.shrink;
  b->lane_count = lanes;
  b->colour_planes = c.color_channels();
  b->gray_plane = ChannelComputer::needs_gray_plane(c) ? b->colour_planes : -1;
  // Exact levels are rounded to multiples of shrink, which may exceed the frame a little.
  const int big_w = max_w * up + shrink, big_h = max_h * up + shrink;
  b->stream_max_w = big_w;
  b->stream_max_h = big_h;
  b->window_rows = ChannelComputer::strip_window_rows(c, big_h);
  const int longest = std::max(big_w, big_h);
  b->axis_capacity = static_cast<int>(resample_axis_capacity(longest, longest));
  b->level0_cells = static_cast<std::size_t>(level_cells_bound(max_w, shrink, p, 0)) *
                    static_cast<std::size_t>(level_cells_bound(max_h, shrink, p, 0));
  Layout::images(c, max_w, max_h, arena, b);
  for (int l = 0; l < lanes; ++l) Layout::lane(l, big_w, longest, arena, b);
  Layout::levels(c, p, max_w, max_h, arena, b);
  // Nested last: arena_bytes() adds their bytes (a measuring arena does not take them).
  for (int l = 0; l < lanes; ++l)
    b->lanes[l].channels.init(c, big_w, big_h, arena, ChannelComputer::Input::kConvertedOnly);
}

std::size_t Pyramid::arena_bytes(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width,
                                 int max_height, int lanes) {
  if (check_config(channels, pyramid) != Status::kOk || !supported_size(pyramid, max_width, max_height) ||
      !level_count_supported(channels, pyramid, max_width, max_height) || lanes < 1 || lanes > kMaxLanes)
    return 0;
  const std::size_t own = measure_layout<Buffers>(
      [&](Arena& measuring, Buffers* b) { lay_out(channels, pyramid, max_width, max_height, lanes, measuring, b); });
  // The nested ChannelComputer::init() refuses a measuring arena, so add its bytes here.
  const int up = 1 << pyramid.octave_up;
  const std::size_t nested = ChannelComputer::layout_bytes(channels, max_width * up + channels.shrink,
                                                           max_height * up + channels.shrink,
                                                           ChannelComputer::Input::kConvertedOnly);
  std::size_t total = own;
  for (int l = 0; l < lanes; ++l) total = Arena::add(total, nested);
  total = Arena::with_alignment_slack(total);
  return total == Arena::kImpossible ? 0 : total;
}

Status Pyramid::init(const ChannelConfig& channels, const PyramidConfig& pyramid, int max_width, int max_height,
                     Arena& arena, int lanes) {
  ready_ = false;
  level_count_ = 0;
  if (const Status s = check_config(channels, pyramid); s != Status::kOk) return s;
  if (lanes < 1 || lanes > kMaxLanes) return Status::kBadConfig;
  if (!supported_size(pyramid, max_width, max_height)) return Status::kBadImageSize;
  if (!level_count_supported(channels, pyramid, max_width, max_height)) return Status::kBadConfig;
  if (arena.measuring()) return Status::kNullPointer;
  Buffers* b = place_layout<Buffers>(arena, [&](Arena& into, Buffers* fresh) {
    lay_out(channels, pyramid, max_width, max_height, lanes, into, fresh);
  });
  if (b == nullptr) return Status::kArenaTooSmall;
  buffers_ = b;
  channel_config_ = channels;
  pyramid_config_ = pyramid;
  bound_ = FrameBound{max_width, max_height};
  ready_ = true;
  return Status::kOk;
}

Status Pyramid::compute(const ImageView& frame, const WorkerPool& pool) {
  level_count_ = 0;
  if (!ready_) return Status::kNotInitialised;
  if (const Status s = validate(frame); s != Status::kOk) return s;
  if (!bound_.admits(frame.width, frame.height)) return Status::kFrameTooLarge;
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
  b.full.width = frame.width;
  b.full.height = frame.height;
  Status s = carve_levels(frame.height, frame.width, n);
  if (s == Status::kOk) {
    if (pool.parallel_for != nullptr && b.lane_count > 1 && lanes_can_split(n)) {
      s = compute_in_lanes(frame, n, pool);
    } else {
      float* colour[3] = {b.full.plane[0], b.full.plane[1], b.full.plane[2]};
      // Converted as the first exact level's strips ask for the rows (see compute_exact).
      FrameRows converting(frame, channel_config_, colour, b.gray_plane >= 0 ? b.full.plane[b.gray_plane] : nullptr,
                           b.full.stride);
      OctaveBase base{&b.full, &converting};
      s = compute_octaves(b.lanes[0], 0, frame.height, frame.width, n, &base);
    }
  }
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
                   int end, float* const* to, std::ptrdiff_t to_stride, int* sub_begin, int* sub_index, float* scratch,
                   std::size_t scratch_floats) {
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

// Rows of an exact-level image resampled from `from` on request (ChannelComputer's strips),
// through the lane's strip and scratch.
class Pyramid::StreamedImage final : public ConvertedRows {
 public:
  StreamedImage(const Buffers& b, Lane& lane, const SourceImage& from, int planes, int w, int h)
      : b_(b), lane_(lane), from_(from), planes_(planes) {
    build_resample_axis(from.width, w, lane.x_begin, lane.x_index, lane.x_weight, &ax_);
    build_resample_axis(from.height, h, lane.y_begin, lane.y_index, lane.y_weight, &ay_);
    width_ = w;
    height_ = h;
  }
  bool rows(int begin, int end, ConvertedImage* out) override {
    if (begin < 0 || end > height_ || end - begin > lane_.rows.max_height) return false;
    if (!resample_rows(from_, planes_, ax_, ay_, begin, end, lane_.rows.plane, lane_.rows.stride, lane_.sub_begin,
                       lane_.sub_index, lane_.resample_scratch, lane_.resample_scratch_floats))
      return false;
    *out = ConvertedImage{};
    for (int i = 0; i < b_.colour_planes; ++i) out->colour[i] = lane_.rows.plane[i];
    out->gray = b_.gray_plane >= 0 ? lane_.rows.plane[b_.gray_plane] : nullptr;
    out->width = width_;
    out->height = height_;
    out->stride = lane_.rows.stride;
    return true;
  }

 private:
  const Buffers& b_;
  Lane& lane_;
  const SourceImage& from_;
  int planes_;
  int width_ = 0, height_ = 0;
  ResampleAxis ax_, ay_;
};

// Resamples every plane of `from` to w x h into `to` (ratio 1, as chnsPyramid does), a strip
// of rows at a time (bounded scratch: the lane's).
class Pyramid::ImageResampler {
 public:
  static bool resample(const Buffers& b, Lane& lane, const SourceImage& from, SourceImage* to, int w, int h);
};

bool Pyramid::ImageResampler::resample(const Buffers& b, Lane& lane, const SourceImage& from, SourceImage* to, int w,
                                       int h) {
  const int planes = b.colour_planes + (b.gray_plane >= 0 ? 1 : 0);
  ResampleAxis ax, ay;
  build_resample_axis(from.width, w, lane.x_begin, lane.x_index, lane.x_weight, &ax);
  build_resample_axis(from.height, h, lane.y_begin, lane.y_index, lane.y_weight, &ay);
  for (int y = 0; y < h; y += b.window_rows) {
    float* to_rows[kMaxSourcePlanes] = {nullptr, nullptr, nullptr, nullptr};
    for (int i = 0; i < planes; ++i) to_rows[i] = to->plane[i] + static_cast<std::ptrdiff_t>(y) * to->stride;
    if (!resample_rows(from, planes, ax, ay, y, std::min(h, y + b.window_rows), to_rows, to->stride, lane.sub_begin,
                       lane.sub_index, lane.resample_scratch, lane.resample_scratch_floats))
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

Status Pyramid::carve_levels(int height, int width, int n) {
  Buffers& b = *buffers_;
  const int shrink = channel_config_.shrink;
  const int channels = channel_config_.channel_count();
  const int pad_h = round_cells(pyramid_config_.pad_h, shrink), pad_w = round_cells(pyramid_config_.pad_w, shrink);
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
  return Status::kOk;
}

namespace {

// A whole image as the channel computer's converted input.
ConvertedImage converted_view(const SourceImage& img, int colour_planes, int gray_plane) {
  ConvertedImage converted;
  for (int i = 0; i < colour_planes; ++i) converted.colour[i] = img.plane[i];
  converted.gray = gray_plane >= 0 ? img.plane[gray_plane] : nullptr;
  converted.width = img.width;
  converted.height = img.height;
  converted.stride = img.stride;
  return converted;
}

}  // namespace

// The image of the exact level at scale s (w1 x h1 pixels): the frame itself, an image resampled whole
// (the scale-1/2 image from the frame, the smaller octaves' from it, in `small`), or null for
// an image streamed from the frame. A pending frame is converted in full first unless the
// level is the frame.
struct Pyramid::ExactImage {
  static Status find(Buffers& b, Lane& lane, double s, int w1, int h1, bool is_frame, OctaveBase* base,
                     const SourceImage** img);
};

Status Pyramid::ExactImage::find(Buffers& b, Lane& lane, double s, int w1, int h1, bool is_frame, OctaveBase* base,
                                 const SourceImage** img) {
  *img = base->image;
  if (is_frame) return Status::kOk;
  if (base->pending_frame != nullptr) {
    base->pending_frame->convert_rest();
    base->pending_frame = nullptr;
  }
  if (w1 < 1 || h1 < 1) return Status::kInternalError;  // cannot happen: levels are >= 4 cells
  SourceImage* target = s == 0.5 ? &b.half : base->image == &b.half ? &b.small : nullptr;
  *img = target;
  if (target == nullptr) {
    // Cannot happen (nor streaming from the scale-1/2 image: see lay_out).
    if (w1 > b.stream_max_w || h1 > b.stream_max_h || base->image == &b.half) return Status::kInternalError;
    return Status::kOk;
  }
  // Cannot happen for frames within the init size (lay_out sized both images for them).
  if (w1 > target->max_width || h1 > target->max_height) return Status::kInternalError;
  if (!ImageResampler::resample(b, lane, *base->image, target, w1, h1)) return Status::kInternalError;
  return Status::kOk;
}

// The channels of exact level e into the lane's channel computer. A pending frame is
// converted as the strips of the level that is the frame itself ask for its rows; every other
// use of b.full comes after the rest is converted.
Status Pyramid::compute_exact(Lane& lane, int e, int height, int width, OctaveBase* base, ChannelPlanes* exact) {
  Buffers& b = *buffers_;
  const int shrink = channel_config_.shrink;
  const double s = b.scales[e].scale;
  const int h1 = round_cells(height * s, shrink) * shrink, w1 = round_cells(width * s, shrink) * shrink;
  const SourceImage* img = nullptr;  // the level's image when held whole, null when streamed
  const bool is_frame = h1 == height && w1 == width;
  if (const Status st = ExactImage::find(b, lane, s, w1, h1, is_frame, base, &img); st != Status::kOk) return st;
  // The toolbox resamples the scales below 1/2 from the scale-1/2 image.
  const PyramidConfig& p = pyramid_config_;
  if (s == 0.5 && img != nullptr && (p.approx > 0 || p.per_octave == 1)) base->image = img;
  if (img == &b.full && base->pending_frame != nullptr) {
    FrameRows& frame = *base->pending_frame;
    if (const Status st = lane.channels.compute_rows(frame, img->width, img->height, exact); st != Status::kOk)
      return st;
    frame.convert_rest();  // the rows below the last multiple of shrink, for later resampling
    base->pending_frame = nullptr;
    return Status::kOk;
  }
  if (img != nullptr)
    return lane.channels.compute_converted(converted_view(*img, b.colour_planes, b.gray_plane), exact);
  const int planes = b.colour_planes + (b.gray_plane >= 0 ? 1 : 0);
  StreamedImage streamed(b, lane, *base->image, planes, w1, h1);
  const Status st = lane.channels.compute_rows(streamed, w1, h1, exact);
  // The streamed sizes were checked against lay_out's above: a size or source failure here is
  // a sizing bug, not the caller's frame.
  return st == Status::kFrameTooLarge ? Status::kInternalError : st;
}

// Level i (whose reference is exact level e, with channels `exact`): its interior
// approximated from them, or post-smoothed when i is e itself, then its borders.
Status Pyramid::finish_level(Lane& lane, int i, int e, const ChannelPlanes& exact) {
  Buffers& b = *buffers_;
  const ChannelConfig& c = channel_config_;
  const PyramidConfig& p = pyramid_config_;
  const ChannelKernels& k = channel_kernels(c.arithmetic);
  const int pad_h = round_cells(p.pad_h, c.shrink), pad_w = round_cells(p.pad_w, c.shrink);
  ChannelPlanes& out = b.level_planes[i];
  const int rows = out.height - 2 * pad_h, cols = out.width - 2 * pad_w;
  const LevelPlan* plan = nullptr;
  if (i != e) {
    // Each level is finished by one lane per frame: its plan is only ever built by that lane.
    LevelPlan& kept = b.plans[i];
    if (!kept.ready() &&
        !plan_level(p, exact.width, exact.height, cols, rows, b.scales[i].scale / b.scales[e].scale, &kept))
      return Status::kInternalError;  // cannot happen for frames within the init size (see lay_out)
    plan = &kept;
  }
  if (plan != nullptr)
    approximate_level(k, c, *plan, exact, out, pad_h, pad_w, lane.resample_scratch, lane.smooth_scratch);
  for (int ch = 0; ch < c.channel_count(); ++ch) {
    float* interior = out.plane(ch) + static_cast<std::ptrdiff_t>(pad_h) * out.row_stride + pad_w;
    if (plan == nullptr)
      k.conv_tri(exact.plane(ch), exact.row_stride, interior, out.row_stride, cols, rows, c.post_smooth_radius,
                 lane.smooth_scratch);
    const bool replicate = channel_kind(c, ch) == ChannelKind::kColor;
    if (replicate || !b.zero_borders_written)
      pad_plane(out.plane(ch), out.row_stride, rows, cols, pad_h, pad_w, replicate);
  }
  return Status::kOk;
}

// Exact levels first..n-1 in order, each followed by the levels that reference it.
Status Pyramid::compute_octaves(Lane& lane, int first, int height, int width, int n, OctaveBase* base) {
  const Buffers& b = *buffers_;
  for (int e = first; e < n; ++e) {
    if (!b.scales[e].exact) continue;
    ChannelPlanes exact;
    if (const Status s = compute_exact(lane, e, height, width, base, &exact); s != Status::kOk) return s;
    for (int i = 0; i < n; ++i)
      if (b.scales[i].reference == e)
        if (const Status s = finish_level(lane, i, e, exact); s != Status::kOk) return s;
  }
  return Status::kOk;
}

// Two lanes split the pyramid at its first exact level, which nothing else reads: the
// octaves below it start from the converted frame (the scale-1/2 image, resampled from it),
// not from its channels. It needs another exact level, and must not be the scale-1/2 image.
bool Pyramid::lanes_can_split(int n) const {
  const Buffers& b = *buffers_;
  if (n < 2 || !b.scales[0].exact || b.scales[0].scale == 0.5) return false;
  for (int e = 1; e < n; ++e)
    if (b.scales[e].exact) return true;
  return false;
}

// The pyramid on two lanes, in three rounds of pool tasks (each round's tasks write disjoint
// memory; a round starts when the previous one has returned):
//   1. the frame converted, one band of rows per lane;
//   2. lane 0: the first exact level's channels;  lane 1: every other exact level, each with
//      its levels (the scale-1/2 image from the frame, the smaller octaves from it);
//   3. the first exact level's own levels, shared out level by level over the lanes.
// Every level is computed by the same arithmetic as on one lane, so the pyramid is identical.
struct Pyramid::LaneRounds {
  Pyramid* pyramid;
  const ImageView* frame;
  int n;
  std::atomic<int> next_level{0};
  Status status[kMaxLanes];

  // Round 1: the lane's band of frame rows converted.
  static void convert_band(void* context, int lane) {
    LaneRounds& r = *static_cast<LaneRounds*>(context);
    Buffers& buf = *r.pyramid->buffers_;
    const int begin = static_cast<int>(static_cast<long long>(r.frame->height) * lane / buf.lane_count);
    const int end = static_cast<int>(static_cast<long long>(r.frame->height) * (lane + 1) / buf.lane_count);
    float* colour[3] = {buf.full.plane[0], buf.full.plane[1], buf.full.plane[2]};
    ChannelComputer::convert_rows(*r.frame, r.pyramid->channel_config_, colour,
                                  buf.gray_plane >= 0 ? buf.full.plane[buf.gray_plane] : nullptr, buf.full.stride,
                                  begin, end);
  }
  // Round 2: lane 0 the first exact level's channels, lane 1 every other exact level and its levels.
  static void split_octaves(void* context, int lane) {
    LaneRounds& r = *static_cast<LaneRounds*>(context);
    Pyramid& pyr = *r.pyramid;
    Buffers& buf = *pyr.buffers_;
    OctaveBase base{&buf.full, nullptr};
    const int h = r.frame->height, w = r.frame->width;
    r.status[lane] = lane == 0 ? pyr.compute_exact(buf.lanes[0], 0, h, w, &base, &buf.first_exact)
                               : pyr.compute_octaves(buf.lanes[1], 1, h, w, r.n, &base);
  }
  // Round 3: the first exact level's own levels, each taken by the next lane free.
  static void finish_first_levels(void* context, int lane) {
    LaneRounds& r = *static_cast<LaneRounds*>(context);
    Pyramid& pyr = *r.pyramid;
    Buffers& buf = *pyr.buffers_;
    for (int i = r.next_level.fetch_add(1); i < r.n; i = r.next_level.fetch_add(1)) {
      if (buf.scales[i].reference != 0) continue;
      const Status s = pyr.finish_level(buf.lanes[lane], i, 0, buf.first_exact);
      if (s != Status::kOk) r.status[lane] = s;
    }
  }
  Status first_failure(int lanes) const {
    for (int l = 0; l < lanes; ++l)
      if (status[l] != Status::kOk) return status[l];
    return Status::kOk;
  }
};

Status Pyramid::compute_in_lanes(const ImageView& frame, int n, const WorkerPool& pool) {
  LaneRounds rounds;
  rounds.pyramid = this;
  rounds.frame = &frame;
  rounds.n = n;
  const int lanes = buffers_->lane_count;
  run_tasks(pool, lanes, &LaneRounds::convert_band, &rounds);
  for (Status& s : rounds.status) s = Status::kOk;
  run_tasks(pool, 2, &LaneRounds::split_octaves, &rounds);
  if (const Status s = rounds.first_failure(lanes); s != Status::kOk) return s;
  run_tasks(pool, lanes, &LaneRounds::finish_first_levels, &rounds);
  return rounds.first_failure(lanes);
}

}  // namespace ubd
