// ChannelComputer: the toolbox's chnsCompute on one frame, in arena memory.
//
// Order of work (DESIGN.md section 2), on the frame cropped to a multiple of shrink:
//   colour planes --convTri(pre_smooth)--> smoothed colour  (aggregated: colour channels)
//   smoothed colour --gradMag--> M, O;  M --convTri(norm_radius)--> S;  M = M / (S + c)
//   M (aggregated: magnitude channel), gradHist(M, O) (histogram channels),
//   grey --LBP--> codes (aggregated: LBP channel).
// Without colour channels the gradients are taken on the smoothed grey plane.
// These full-resolution stages run one horizontal strip of output rows at a time, each
// stage on the strip widened by the halo rows the later filters read (compute_strip), so
// that their planes are strip-sized (the 640x480 pyramid's working planes: 8.4 -> 2.0 MB);
// the input rows come from a ConvertedRows source (a whole image, or the pyramid's rows
// resampled on request).
#include "engine/channels/channels.h"

#include <algorithm>
#include <new>

#include "simd/channel_kernels.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd {
namespace {

constexpr int kMaxShrink = 64;
constexpr int kMaxRadius = 64;
constexpr int kMaxOrientBins = 32;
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
  std::ptrdiff_t stride = 0;  // floats per row of every plane below
  float* colour[3] = {nullptr, nullptr, nullptr};  // converted frame (Input::kFrames), whole frame
  float* gray = nullptr;                           // converted grey plane (Input::kFrames), whole frame
  // The rest holds one horizontal strip at a time (window_rows rows), see kStripRows below.
  int window_rows = 0;
  float* smooth[3] = {nullptr, nullptr, nullptr};  // pre-smoothed gradient input
  float* mag = nullptr;
  float* ori = nullptr;
  float* norm = nullptr;     // triangle-filtered magnitude
  float* lbp = nullptr;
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
// at a time so that their planes are strip-sized and stay in cache; each stage recomputes
// the few halo rows its successor's filter reaches into (the strips are independent).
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

// Rows [begin, end) of the frame one stage works on for a strip: the strip widened by a
// halo, clipped to the frame (where the kernel's own border rule is the frame's).
struct RowSpan {
  int begin = 0, end = 0;
  int rows() const { return end - begin; }
};
RowSpan widen(int begin, int end, int halo, int height) {
  return RowSpan{begin - halo > 0 ? begin - halo : 0, end + halo < height ? end + halo : height};
}
}  // namespace

// Runs on a measuring arena (sizes) and on the real one (pointers): one code path for both.
void ChannelComputer::lay_out(const ChannelConfig& c, int max_w, int max_h, Input input, Arena& arena,
                              Buffers* b) {
  b->stride = aligned_stride(max_w);
  const std::size_t plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(max_h);
  const bool gray_plane = needs_gray_plane(c);
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  if (input == Input::kFrames) {
    for (int i = 0; i < c.color_channels(); ++i) b->colour[i] = arena.allocate<float>(plane);
    if (gray_plane) b->gray = arena.allocate<float>(plane);
  }
  // Strip planes: the widest window any stage of one strip covers (the pre-smoothing's).
  const int window = strip_window_rows(c, max_h);
  b->window_rows = window;
  const std::size_t strip_plane = static_cast<std::size_t>(b->stride) * static_cast<std::size_t>(window);
  const int smoothed = c.pre_smooth_radius > 0 ? smoothed_planes(c) : 0;
  for (int i = 0; i < smoothed; ++i) b->smooth[i] = arena.allocate<float>(strip_plane);
  if (gradients) {
    b->mag = arena.allocate<float>(strip_plane);
    if (c.orient_bins > 0) b->ori = arena.allocate<float>(strip_plane);
  }
  // Once a strip's gradients are taken, its first smoothed plane is free: it then holds the
  // smoothed magnitude S and, after the normalisation, the LBP codes.
  if (gradients && c.norm_radius > 0) b->norm = smoothed > 0 ? b->smooth[0] : arena.allocate<float>(strip_plane);
  if (c.lbp) b->lbp = smoothed > 0 ? b->smooth[0] : arena.allocate<float>(strip_plane);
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
  if (c.orient_bins < 0 || c.orient_bins > kMaxOrientBins) return Status::kBadConfig;
  if (!(c.norm_const > 0)) return Status::kBadConfig;
  if (c.color != ColorMode::kNone && c.color != ColorMode::kLuv && c.color != ColorMode::kGray)
    return Status::kBadConfig;
  if (c.channel_count() < 1) return Status::kBadConfig;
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

Status ChannelComputer::init(const ChannelConfig& config, int max_width, int max_height, Arena& arena,
                             Input input) {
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

void ChannelComputer::convert(const ImageView& frame, const ChannelConfig& config, float* const colour[3],
                              float* gray, std::ptrdiff_t stride) {
  const ChannelKernels& k = channel_kernels();
  const PixelLayout layout = layout_of(frame.format);
  // The reference converts with its approximate reciprocal only when the pixel count is a
  // multiple of 4 (its SSE path), else with exact division: follow it, for golden fidelity.
  const bool reference_sse_path = (static_cast<long long>(frame.width) * frame.height) % 4 == 0;
  if (config.color == ColorMode::kLuv && reference_sse_path)
    k.luv(frame.data, frame.stride, layout, frame.width, frame.height, colour[0], colour[1], colour[2], stride);
  else if (config.color == ColorMode::kLuv)
    scalar::luv_exact_division(frame.data, frame.stride, layout, frame.width, frame.height, colour[0], colour[1],
                               colour[2], stride);
  else if (config.color == ColorMode::kGray)
    k.gray(frame.data, frame.stride, layout, frame.width, frame.height, colour[0], stride);
  if (gray != nullptr) k.gray(frame.data, frame.stride, layout, frame.width, frame.height, gray, stride);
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
  convert(cropped, config_, b.colour, b.gray, b.stride);
  ConvertedImage image;
  for (int i = 0; i < 3; ++i) image.colour[i] = b.colour[i];
  image.gray = b.gray;
  image.width = cropped.width;
  image.height = cropped.height;
  image.stride = b.stride;
  return compute_converted(image, out);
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
  for (int cy = 0; cy < cells_h; cy += strip_cells)
    if (const Status s = compute_strip(source, planes, cy * shrink, std::min(cells_h, cy + strip_cells) * shrink);
        s != Status::kOk)
      return s;
  *out = planes;
  return Status::kOk;
}

// One strip: output cell rows [y0, y1) / shrink of every channel. Each stage runs on the
// rows its successor reads (the strip widened by that successor's halo, clipped to the
// frame): a row of a stage's output is only kept where the stage saw all the rows it needs,
// so every kept value equals the whole-frame computation's bit for bit.
Status ChannelComputer::compute_strip(ConvertedRows& rows, ChannelPlanes& planes, int y0, int y1) {
  const ChannelKernels& k = channel_kernels();
  const ChannelConfig& c = config_;
  Buffers& b = *buffers_;
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  const int shrink = c.shrink;
  const int w = planes.width * shrink, h = planes.height * shrink;
  const int cells_w = planes.width;
  const int cell_row = y0 / shrink, cell_rows = (y1 - y0) / shrink;
  const Halos halo = halos_of(c);
  const RowSpan mag_rows = widen(y0, y1, halo.mag, h);
  const RowSpan smooth_rows = widen(y0, y1, halo.smooth, h);
  const RowSpan colour_rows = widen(y0, y1, halo.colour, h);
  // Every input row any stage of this strip reads (the LBP reads one row beyond the strip).
  const RowSpan input_rows = widen(y0, y1, std::max(halo.colour, 1), h);
  ConvertedImage image;
  if (!rows.rows(input_rows.begin, input_rows.end, &image)) return Status::kFrameTooLarge;
  if (const Status s = check_source(image); s != Status::kOk) return s;
  const float* gray = c.color == ColorMode::kGray ? image.colour[0] : image.gray;
  auto image_row = [&](const float* plane, int y) {
    return plane + static_cast<std::ptrdiff_t>(y - input_rows.begin) * image.stride;
  };
  auto strip_row = [&](float* plane, const RowSpan& span, int y) {
    return plane + static_cast<std::ptrdiff_t>(y - span.begin) * b.stride;
  };
  auto cells_of = [&](int ch) { return planes.plane(ch) + static_cast<std::ptrdiff_t>(cell_row) * cells_w; };
  const float mean = block_mean_multiplier(shrink);

  // Gradient input rows smooth_rows: the pre-smoothed colour planes (or grey plane without colour).
  const int sources = smoothed_planes(c);
  const float* source[3] = {nullptr, nullptr, nullptr};  // at row smooth_rows.begin
  std::ptrdiff_t source_stride = image.stride;
  for (int i = 0; i < sources; ++i) {
    const float* raw = c.color_channels() > 0 ? image.colour[i] : gray;
    if (c.pre_smooth_radius > 0) {
      k.conv_tri(image_row(raw, colour_rows.begin), image.stride, b.smooth[i], b.stride, w, colour_rows.rows(),
                 c.pre_smooth_radius, b.scratch);
      source[i] = strip_row(b.smooth[i], colour_rows, smooth_rows.begin);
      source_stride = b.stride;
    } else {
      source[i] = image_row(raw, smooth_rows.begin);
    }
  }
  auto source_row = [&](int i, int y) { return source[i] + static_cast<std::ptrdiff_t>(y - smooth_rows.begin) * source_stride; };
  int ch = 0;
  // Colour channels first: their smoothed planes are reused below.
  for (int i = 0; i < c.color_channels(); ++i, ++ch)
    k.aggregate(source_row(i, y0), source_stride, cells_w, cell_rows, shrink, mean, cells_of(ch), cells_w);
  float* mag = nullptr;  // normalised magnitude at row y0
  float* ori = nullptr;
  if (gradients) {
    k.grad_mag(source, sources, source_stride, w, smooth_rows.rows(), b.mag, b.ori, b.stride);
    mag = strip_row(b.mag, smooth_rows, y0);
    ori = b.ori != nullptr ? strip_row(b.ori, smooth_rows, y0) : nullptr;
    if (c.norm_radius > 0) {
      k.conv_tri(strip_row(b.mag, smooth_rows, mag_rows.begin), b.stride, b.norm, b.stride, w, mag_rows.rows(),
                 c.norm_radius, b.scratch);
      k.grad_mag_norm(mag, strip_row(b.norm, mag_rows, y0), b.stride, w, y1 - y0, c.norm_const);
    }
  }
  if (c.grad_mag) k.aggregate(mag, b.stride, cells_w, cell_rows, shrink, mean, cells_of(ch++), cells_w);
  if (c.orient_bins > 0) {
    k.grad_hist(mag, ori, b.stride, w, y1 - y0, shrink, c.orient_bins, cells_of(ch), cells_w,
                planes.channel_stride);
    ch += c.orient_bins;
  }
  if (c.lbp) {
    const RowSpan lbp_rows = widen(y0, y1, 1, h);  // LBP compares with the rows above and below
    k.lbp(image_row(gray, lbp_rows.begin), image.stride, w, lbp_rows.rows(), b.lbp, b.stride);
    k.aggregate(strip_row(b.lbp, lbp_rows, y0), b.stride, cells_w, cell_rows, shrink, mean, cells_of(ch++),
                cells_w);
  }
  return Status::kOk;
}

}  // namespace ubd
