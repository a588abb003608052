// ChannelComputer: the toolbox's chnsCompute on one frame, in arena memory.
//
// Order of work (DESIGN.md section 2), on the frame cropped to a multiple of shrink:
//   colour planes --convTri(pre_smooth)--> smoothed colour  (aggregated: colour channels)
//   smoothed colour --gradMag--> M, O;  M --convTri(norm_radius)--> S;  M = M / (S + c)
//   M (aggregated: magnitude channel), gradHist(M, O) (histogram channels),
//   grey --LBP--> codes (aggregated: LBP channel).
// Without colour channels the gradients are taken on the smoothed grey plane.
// These full-resolution stages run one horizontal strip of output rows at a time, top to
// bottom (compute_strip), so that their planes hold a strip and the rows the next strip
// reads again (RollingRows) and stay in cache; the input rows come from a ConvertedRows
// source (a frame converted on request, a whole image, or the pyramid's rows resampled on
// request).
#include "engine/channels/channels.h"

#include <algorithm>
#include <new>

#include "engine/channels/rolling_rows.h"
#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd {
namespace {

constexpr int kMaxShrink = 64;
constexpr int kMaxRadius = 64;
// imResampleMex divides its ratio by (1 + 1e-6) (to keep results below 1 for inputs at 1);
// chnsCompute aggregates through it, so we apply the same factor to stay within rounding.
constexpr float kToolboxResampleBias = static_cast<float>(1 + 1e-6);
constexpr std::ptrdiff_t kRowAlignFloats = 16;  // 64-byte rows

std::ptrdiff_t aligned_stride(int width) {
  return (static_cast<std::ptrdiff_t>(width) + kRowAlignFloats - 1) / kRowAlignFloats * kRowAlignFloats;
}

PixelLayout layout_of(PixelFormat f) {
  switch (f) {
    case PixelFormat::kRgb8: return PixelLayout{3, 0, 1, 2};
    case PixelFormat::kBgr8: return PixelLayout{3, 2, 1, 0};
    case PixelFormat::kRgba8: return PixelLayout{4, 0, 1, 2};
    case PixelFormat::kBgra8: return PixelLayout{4, 2, 1, 0};
    case PixelFormat::kGray8: return PixelLayout{1, 0, 0, 0};
  }
  return PixelLayout{};
}

// Multiplier of the block mean, computed as imResampleMex does for integer factors.
float block_mean_multiplier(int shrink) {
  float r = 1.0f;
  r /= static_cast<float>(shrink);
  r /= kToolboxResampleBias;
  return r / static_cast<float>(shrink);
}

}  // namespace

struct ChannelComputer::Buffers {
  std::ptrdiff_t stride = 0;                       // floats per row of every plane below
  float* colour[3] = {nullptr, nullptr, nullptr};  // converted frame (Input::kFrames), whole frame
  float* gray = nullptr;                           // converted grey plane (Input::kFrames), whole frame
  // The rest holds a few strips' rows at a time (window_rows rows), see kStripRows below.
  int window_rows = 0;
  RollingRows smooth;        // pre-smoothed gradient input (colour planes, or the grey plane)
  RollingRows grad;          // plane 0: magnitude (raw below the strip, normalised in it),
                             // 1: orientation as acos table indices (int32, grad_hist_acos_index)
  RowStash smooth_stash;     // pre-smoothed rows a smoothing run would spoil (pre_smooth_radius rows)
  RowStash raw_mag;          // raw magnitude rows the next strip's normalisation filter reads
  int smooth_done = 0;       // frame rows [0, smooth_done) of the current image are pre-smoothed
  int grad_done = 0;         // ... and [0, grad_done) have their (raw) gradients
  float* norm = nullptr;     // triangle-filtered magnitude of one strip
  float* lbp = nullptr;      // LBP codes of one strip
  float* scratch = nullptr;  // conv_tri's row pass
  float* out = nullptr;      // aggregated channels, whole frame
};

namespace {
// Planes pre-smoothed for the gradients: the colour planes, or the grey plane without colour.
int smoothed_planes(const ChannelConfig& c) {
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  return c.color_channels() > 0 ? c.color_channels() : (gradients ? 1 : 0);
}

// Output rows per strip (before rounding to a multiple of shrink). The full-resolution
// stages (pre-smoothing, gradients, normalisation, histograms, LBP) run one strip of rows
// at a time so that their planes are strip-sized and stay in cache. Each stage keeps the
// rows the next strip still reads (RollingRows), so it only recomputes the rows its own
// filter spoils at the strip's edge, not the halo of every later stage.
constexpr int kStripRows = 64;

// Halo rows above/below a strip's output that each stage must produce correctly.
struct Halos {
  int mag = 0;     // rows of raw magnitude the normalisation filter reads
  int smooth = 0;  // rows of smoothed input the gradients read
  int colour = 0;  // rows of converted input the pre-smoothing reads
};

Halos halos_of(const ChannelConfig& c) {
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  Halos h;
  h.mag = gradients ? c.norm_radius : 0;
  h.smooth = gradients ? h.mag + 1 : 0;
  h.colour = h.smooth + c.pre_smooth_radius;
  return h;
}

int strip_rows(const ChannelConfig& c) { return (kStripRows + c.shrink - 1) / c.shrink * c.shrink; }

// Rows [begin, end) of the frame a stage works on.
struct RowSpan {
  int begin = 0, end = 0;
  int rows() const { return end - begin; }
  bool empty() const { return end <= begin; }
};
RowSpan widen(int begin, int end, int halo, int height) {
  return RowSpan{begin - halo > 0 ? begin - halo : 0, end + halo < height ? end + halo : height};
}
// The smallest span holding both (an empty span adds nothing).
RowSpan cover(const RowSpan& a, const RowSpan& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return RowSpan{std::min(a.begin, b.begin), std::max(a.end, b.end)};
}
}  // namespace

// Runs on a measuring arena (sizes) and on the real one (pointers): one code path for both.
void ChannelComputer::lay_out(const ChannelConfig& c, int max_w, int max_h, Input input, Arena& arena, Buffers* b) {
  b->stride = aligned_stride(max_w);
  const std::size_t plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(max_h);
  const bool gray_plane = needs_gray_plane(c);
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  if (input == Input::kFrames) {
    for (int i = 0; i < c.color_channels(); ++i) b->colour[i] = arena.allocate<float>(plane);
    if (gray_plane) b->gray = arena.allocate<float>(plane);
  }
  // Window planes: the most rows any stage of one strip holds (the pre-smoothing's).
  const int window = strip_window_rows(c, max_h);
  b->window_rows = window;
  const std::size_t strip_plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(window);
  auto rolling = [&](RollingRows* r, int planes) {
    r->planes = planes;
    r->stride = b->stride;
    r->capacity = window;
    for (int i = 0; i < planes; ++i) r->plane[i] = arena.allocate<float>(strip_plane);
  };
  auto stash = [&](RowStash* s, int rows, int planes) {
    s->rows = rows;
    s->planes = planes;
    const std::size_t floats = static_cast<std::size_t>(rows) * static_cast<std::size_t>(planes) *
                               static_cast<std::size_t>(b->stride);
    if (rows > 0) s->data = arena.allocate<float>(floats);
  };
  const int smoothed = c.pre_smooth_radius > 0 ? smoothed_planes(c) : 0;
  if (smoothed > 0) {
    rolling(&b->smooth, smoothed);
    stash(&b->smooth_stash, c.pre_smooth_radius, smoothed);
  }
  if (gradients) {
    rolling(&b->grad, c.orient_bins > 0 ? 2 : 1);
    stash(&b->raw_mag, c.norm_radius, 1);
  }
  // The normalisation is done with its plane before the LBP runs, which then reuses it.
  // (Decided on the configuration, not on the pointer: a measuring arena hands out nulls.)
  const bool has_norm_plane = gradients && c.norm_radius > 0;
  if (has_norm_plane) b->norm = arena.allocate<float>(strip_plane);
  if (c.lbp) b->lbp = has_norm_plane ? b->norm : arena.allocate<float>(strip_plane);
  b->scratch = arena.allocate<float>(conv_tri_scratch_floats(max_w, window));
  const std::size_t cells = static_cast<std::size_t>(max_w / c.shrink) * static_cast<std::size_t>(max_h / c.shrink);
  b->out = arena.allocate<float>(cells * static_cast<std::size_t>(c.channel_count()));
}

bool ChannelComputer::needs_gray_plane(const ChannelConfig& c) {
  return c.color != ColorMode::kGray && (c.lbp || (c.color == ColorMode::kNone && (c.grad_mag || c.orient_bins > 0)));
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
  Arena measuring;
  measuring.allocate<Buffers>(1);
  Buffers scratch_layout;
  lay_out(config, max_width, max_height, input, measuring, &scratch_layout);
  return measuring.used();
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
  void* slot = arena.allocate<Buffers>(1);
  if (slot == nullptr) return Status::kArenaTooSmall;
  Buffers* b = new (slot) Buffers();
  lay_out(config, max_width, max_height, input, arena, b);
  if (arena.exhausted()) return Status::kArenaTooSmall;
  buffers_ = b;
  config_ = config;
  max_width_ = max_width;
  max_height_ = max_height;
  input_ = input;
  ready_ = true;
  return Status::kOk;
}

void ChannelComputer::convert(const ImageView& frame, const ChannelConfig& config, float* const colour[3], float* gray,
                              std::ptrdiff_t stride) {
  convert_rows(frame, config, colour, gray, stride, 0, frame.height);
}

void ChannelComputer::convert_rows(const ImageView& frame, const ChannelConfig& config, float* const colour[3],
                                   float* gray, std::ptrdiff_t stride, int begin, int end) {
  if (end <= begin) return;
  const ChannelKernels& k = channel_kernels(config.arithmetic);
  const PixelLayout layout = layout_of(frame.format);
  // The reference converts with its approximate reciprocal only when the pixel count is a
  // multiple of 4 (its SSE path), else with exact division: reference arithmetic follows it,
  // for golden fidelity (a property of the whole frame, so the same for every band of its
  // rows). Portable arithmetic divides exactly for every frame (one kernel, k.luv).
  const bool reference_sse_path = config.arithmetic == Arithmetic::kPortable ||
                                  (static_cast<long long>(frame.width) * frame.height) % 4 == 0;
  const std::uint8_t* src = frame.data + static_cast<std::ptrdiff_t>(begin) * frame.stride;
  const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(begin) * stride;
  float* out[3] = {nullptr, nullptr, nullptr};
  for (int i = 0; i < config.color_channels(); ++i) out[i] = colour[i] + offset;
  const int rows = end - begin;
  if (config.color == ColorMode::kLuv && reference_sse_path)
    k.luv(src, frame.stride, layout, frame.width, rows, out[0], out[1], out[2], stride);
  else if (config.color == ColorMode::kLuv)
    scalar::luv_exact_division(src, frame.stride, layout, frame.width, rows, out[0], out[1], out[2], stride);
  else if (config.color == ColorMode::kGray) k.gray(src, frame.stride, layout, frame.width, rows, out[0], stride);
  if (gray != nullptr) k.gray(src, frame.stride, layout, frame.width, rows, gray + offset, stride);
}

FrameRows::FrameRows(const ImageView& frame, const ChannelConfig& config, float* const colour[3], float* gray,
                     std::ptrdiff_t stride)
    : frame_(frame), config_(config), gray_(gray), stride_(stride) {
  for (int i = 0; i < 3; ++i) colour_[i] = colour[i];
}

bool FrameRows::rows(int begin, int end, ConvertedImage* out) {
  if (begin < 0 || end > frame_.height || begin > end) return false;
  if (end > converted_) {
    ChannelComputer::convert_rows(frame_, config_, colour_, gray_, stride_, converted_, end);
    converted_ = end;
  }
  *out = ConvertedImage{};
  const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(begin) * stride_;
  for (int i = 0; i < config_.color_channels(); ++i) out->colour[i] = colour_[i] + offset;
  out->gray = gray_ != nullptr ? gray_ + offset : nullptr;
  out->width = frame_.width;
  out->height = frame_.height;
  out->stride = stride_;
  return true;
}

void FrameRows::convert_rest() {
  ChannelComputer::convert_rows(frame_, config_, colour_, gray_, stride_, converted_, frame_.height);
  converted_ = frame_.height;
}

Status ChannelComputer::compute(const ImageView& frame, ChannelPlanes* out) {
  if (!ready_ || input_ != Input::kFrames) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  if (const Status s = validate(frame); s != Status::kOk) return s;
  if (frame.width > max_width_ || frame.height > max_height_) return Status::kFrameTooLarge;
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
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  for (int i = 0; i < c.color_channels(); ++i)
    if (image.colour[i] == nullptr) return Status::kNullPointer;
  const float* gray = c.color == ColorMode::kGray ? image.colour[0] : image.gray;
  if ((c.lbp || (c.color_channels() == 0 && gradients)) && gray == nullptr) return Status::kNullPointer;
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
  return std::min(max_height, strip_rows(config) + 2 * std::max(halos_of(config).colour, 1));
}

Status ChannelComputer::compute_rows(ConvertedRows& source, int width, int height, ChannelPlanes* out) {
  if (!ready_) return Status::kNotInitialised;
  if (out == nullptr) return Status::kNullPointer;
  const ChannelConfig& c = config_;
  if (width <= 0 || height <= 0) return Status::kBadImageSize;
  if (width > max_width_ || height > max_height_) return Status::kFrameTooLarge;
  if (width < c.shrink || height < c.shrink) return Status::kFrameTooSmall;

  Buffers& b = *buffers_;
  const int shrink = c.shrink;
  const int w = width - width % shrink, h = height - height % shrink;
  const int cells_w = w / shrink, cells_h = h / shrink;

  ChannelPlanes planes;
  planes.data = b.out;
  planes.width = cells_w;
  planes.height = cells_h;
  planes.channels = c.channel_count();
  planes.row_stride = cells_w;
  planes.channel_stride = static_cast<std::size_t>(cells_w) * static_cast<std::size_t>(cells_h);
  // Strips of equal height (a multiple of shrink), so that the last one is not a sliver.
  const int strip_cap = std::min(strip_rows(c), h);
  const int strip_count = (h + strip_cap - 1) / strip_cap;
  const int strip_cells = (cells_h + strip_count - 1) / strip_count;
  b.smooth.reset();
  b.grad.reset();
  b.smooth_done = 0;
  b.grad_done = 0;
  for (int cy = 0; cy < cells_h; cy += strip_cells)
    if (const Status s = compute_strip(source, planes, cy * shrink, std::min(cells_h, cy + strip_cells) * shrink);
        s != Status::kOk)
      return s;
  *out = planes;
  return Status::kOk;
}

// One strip: output cell rows [y0, y1) / shrink of every channel, strips in top-down order.
// Each stage extends the rows it has made (smooth_done, grad_done) to what this strip needs.
// The gradients run on exactly the new rows (the band kernel is told which neighbour rows
// exist); the triangle filters run on the new rows widened by their radius, and the rows
// they get wrong at the top of such a band (their border rule) are already made, so they
// are stashed and put back. Every row equals the whole-frame computation's bit for bit,
// and each row of each stage is made once (up to those few filter border rows).
Status ChannelComputer::compute_strip(ConvertedRows& rows, ChannelPlanes& planes, int y0, int y1) {
  const ChannelKernels& k = channel_kernels(config_.arithmetic);
  const ChannelConfig& c = config_;
  Buffers& b = *buffers_;
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  const int shrink = c.shrink;
  const int w = planes.width * shrink, h = planes.height * shrink;
  const int cells_w = planes.width;
  const int cell_row = y0 / shrink, cell_rows = (y1 - y0) / shrink;
  const int pre = c.pre_smooth_radius;
  const int norm = gradients ? c.norm_radius : 0;
  const int sources = smoothed_planes(c);
  const bool smoothing = pre > 0 && sources > 0;

  // Rows each stage must have made by the end of this strip, and the bands its kernel runs on.
  const int grad_need = gradients ? std::min(h, y1 + norm) : 0;
  const int smooth_need = std::max(c.color_channels() > 0 ? y1 : 0, gradients ? std::min(h, grad_need + 1) : 0);
  const RowSpan grad_new{b.grad_done, grad_need};  // gradient rows to make
  const RowSpan grad_in = grad_new.empty() ? RowSpan{} : widen(grad_new.begin, grad_new.end, 1, h);
  const RowSpan smooth_new{b.smooth_done, smooth_need};  // pre-smoothed rows to make
  const RowSpan smooth_in = smooth_new.empty() ? RowSpan{} : widen(smooth_new.begin, smooth_new.end, pre, h);
  const RowSpan colour_rows = c.color_channels() > 0 ? RowSpan{y0, y1} : RowSpan{};
  const RowSpan lbp_rows = c.lbp ? widen(y0, y1, 1, h) : RowSpan{};  // LBP compares with the rows above/below

  // Converted input rows: what the smoothing reads, or without smoothing what the gradients
  // and the colour channels read directly; and the LBP's grey rows.
  const RowSpan input_rows = cover(smoothing ? smooth_in : cover(grad_in, colour_rows), lbp_rows);
  ConvertedImage image;
  if (!input_rows.empty()) {
    if (!rows.rows(input_rows.begin, input_rows.end, &image)) return Status::kFrameTooLarge;
    if (const Status s = check_source(image); s != Status::kOk) return s;
  }
  const float* gray = c.color == ColorMode::kGray ? image.colour[0] : image.gray;
  auto image_row = [&](const float* plane, int y) {
    return plane + static_cast<std::ptrdiff_t>(y - input_rows.begin) * image.stride;
  };
  auto raw_plane = [&](int i) { return c.color_channels() > 0 ? image.colour[i] : gray; };
  auto cells_of = [&](int ch) { return planes.plane(ch) + static_cast<std::ptrdiff_t>(cell_row) * cells_w; };
  const float mean = block_mean_multiplier(shrink);

  // Pre-smoothing: keep the rows still read, then smooth the new rows' band.
  if (smoothing) {
    const int first_read = std::min(
        {colour_rows.empty() ? h : y0, grad_in.empty() ? h : grad_in.begin, smooth_in.empty() ? h : smooth_in.begin});
    b.smooth.drop_rows_before(std::min(first_read, b.smooth_done), b.smooth_done);
    if (!smooth_new.empty()) {
      if (!b.smooth.holds(smooth_in.begin, smooth_in.end) ||
          !b.smooth_stash.keep(b.smooth, smooth_in.begin, smooth_new.begin))
        return Status::kInternalError;  // cannot happen: the window is sized for a strip's reach
      for (int i = 0; i < sources; ++i)
        k.conv_tri(image_row(raw_plane(i), smooth_in.begin), image.stride, b.smooth.row(i, smooth_in.begin), b.stride,
                   w, smooth_in.rows(), pre, b.scratch);
      b.smooth_stash.put_back(b.smooth);
      b.smooth_done = smooth_need;
    }
  }
  // The gradient input (and colour channel source) rows: smoothed, or converted as they are.
  const float* source[3] = {nullptr, nullptr, nullptr};
  auto source_row = [&](int i, int y) -> const float* {
    return smoothing ? b.smooth.row(i, y) : image_row(raw_plane(i), y);
  };
  const std::ptrdiff_t source_stride = smoothing ? b.stride : image.stride;
  int ch = 0;
  for (int i = 0; i < c.color_channels(); ++i, ++ch)
    k.aggregate(source_row(i, y0), source_stride, cells_w, cell_rows, shrink, mean, cells_of(ch), cells_w);

  if (gradients) {
    // Gradient rows still read: the normalisation filter's reach above this strip.
    const int first_read = std::max(0, y0 - norm);
    b.grad.drop_rows_before(std::min(first_read, b.grad_done), b.grad_done);
    if (!grad_new.empty()) {
      // Only the new rows: the band kernel is told which neighbour rows exist (it reads the
      // smoothed rows grad_in), so no finished row is spoiled and none needs stashing. The
      // orientation plane holds acos table indices, looked up by grad_hist_acos_index.
      if (!b.grad.holds(grad_new.begin, grad_new.end))
        return Status::kInternalError;  // cannot happen: the window is sized for a strip's reach
      for (int i = 0; i < sources; ++i) source[i] = source_row(i, grad_new.begin);
      const bool above = grad_new.begin > 0, below = grad_new.end < h;
      float* new_mag = b.grad.row(0, grad_new.begin);
      if (c.orient_bins > 0)
        k.grad_mag_band_acos_index(source, sources, source_stride, w, grad_new.rows(), above, below, new_mag,
                                   reinterpret_cast<std::int32_t*>(b.grad.row(1, grad_new.begin)), b.stride);
      else
        k.grad_mag_band(source, sources, source_stride, w, grad_new.rows(), above, below, new_mag, nullptr, b.stride);
      b.grad_done = grad_need;
    }
  }
  float* mag = gradients ? b.grad.row(0, y0) : nullptr;
  const std::int32_t* ori =  // acos table indices
      gradients && c.orient_bins > 0 ? reinterpret_cast<const std::int32_t*>(b.grad.row(1, y0)) : nullptr;
  if (gradients && norm > 0) {
    // S from the raw magnitude rows [y0 - norm, y1 + norm); the next strip's S reads the
    // last `norm` raw rows of this one again, so they are kept raw aside and put back once
    // this strip's normalised rows are used.
    const RowSpan s_rows = widen(y0, y1, norm, h);
    k.conv_tri(b.grad.row(0, s_rows.begin), b.stride, b.norm, b.stride, w, s_rows.rows(), norm, b.scratch);
    if (!b.raw_mag.keep(b.grad, std::max(y0, y1 - norm), y1))
      return Status::kInternalError;  // cannot happen: the stash holds norm rows (plane 0 only)
    k.grad_mag_norm(mag, b.norm + static_cast<std::ptrdiff_t>(y0 - s_rows.begin) * b.stride, b.stride, w, y1 - y0,
                    c.norm_const);
  }
  if (c.grad_mag) k.aggregate(mag, b.stride, cells_w, cell_rows, shrink, mean, cells_of(ch++), cells_w);
  if (c.orient_bins > 0) {
    k.grad_hist_acos_index(mag, ori, b.stride, w, y1 - y0, shrink, c.orient_bins, cells_of(ch), cells_w,
                           planes.channel_stride);
    ch += c.orient_bins;
  }
  if (gradients && norm > 0) {
    b.raw_mag.put_back(b.grad);
  }
  if (c.lbp) {
    k.lbp(image_row(gray, lbp_rows.begin), image.stride, w, lbp_rows.rows(), b.lbp, b.stride);
    k.aggregate(b.lbp + static_cast<std::ptrdiff_t>(y0 - lbp_rows.begin) * b.stride, b.stride, cells_w, cell_rows,
                shrink, mean, cells_of(ch++), cells_w);
  }
  return Status::kOk;
}

}  // namespace ubd
