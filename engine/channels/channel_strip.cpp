// ChannelComputer's strip schedule (STRIP SCHEDULE and BUFFERS in channels.h): one strip of
// output rows through every full-resolution stage, each stage extending the rows it has made
// (Buffers::smooth_done, grad_done) to what this strip needs.
//
// The gradients run on exactly their new rows (the band kernel is told which neighbour rows
// exist); the triangle filters run on their new rows widened by their radius, and the rows
// such a band's border rule gets wrong at its top are already final, so they are stashed and
// put back. Every row equals the whole-frame computation's bit for bit, and each row of each
// stage is made once (up to those few filter border rows).
#include <algorithm>
#include <cstdint>

#include "engine/channels/channel_buffers.h"
#include "engine/channels/row_span.h"
#include "simd/channel_kernels.h"

namespace ubd {
namespace {

using strip_geometry::has_gradients;
using strip_geometry::smoothed_planes;

// imResampleMex divides its ratio by (1 + 1e-6) (to keep results below 1 for inputs at 1);
// chnsCompute aggregates through it, so we apply the same factor to stay within rounding.
constexpr float kToolboxResampleBias = static_cast<float>(1 + 1e-6);

// Multiplier of the block mean, computed as imResampleMex does for integer factors.
float block_mean_multiplier(int shrink) {
  float multiplier = 1.0f;
  multiplier /= static_cast<float>(shrink);
  multiplier /= kToolboxResampleBias;
  return multiplier / static_cast<float>(shrink);
}

// The frame rows one strip's stages read and make (empty for a stage that does not run).
struct StripRows {
  RowSpan out;         // the strip's output pixel rows [y0, y1)
  RowSpan smooth_new;  // pre-smoothed rows to make: up to what the gradients and colour channels read
  RowSpan smooth_in;   // the converted rows they are filtered from (pre_smooth_radius more each side)
  RowSpan grad_new;    // gradient rows to make: up to what the normalisation filter reads
  RowSpan grad_in;     // the smoothed rows they are taken from (one more each side)
  RowSpan colour;      // the rows the colour channels aggregate
  RowSpan lbp;         // the grey rows the LBP reads (it compares with the rows above and below)
  RowSpan input;       // every converted row the strip reads: what it asks its source for
};

// smooth_done and grad_done: the rows made by the strips above; height: the image's rows.
StripRows plan_strip_rows(const ChannelConfig& config, int smooth_done, int grad_done, int y0, int y1, int height) {
  const bool gradients = has_gradients(config);
  const int grad_need = gradients ? std::min(height, y1 + config.norm_radius) : 0;
  const int colour_need = config.color_channels() > 0 ? y1 : 0;
  const int smooth_need = std::max(colour_need, gradients ? std::min(height, grad_need + 1) : 0);
  StripRows plan;
  plan.out = RowSpan{y0, y1};
  plan.grad_new = RowSpan{grad_done, grad_need};
  plan.grad_in = plan.grad_new.empty() ? RowSpan{} : plan.grad_new.widened(1, height);
  plan.smooth_new = RowSpan{smooth_done, smooth_need};
  plan.smooth_in = plan.smooth_new.empty() ? RowSpan{} : plan.smooth_new.widened(config.pre_smooth_radius, height);
  plan.colour = config.color_channels() > 0 ? plan.out : RowSpan{};
  plan.lbp = config.lbp ? plan.out.widened(1, height) : RowSpan{};
  // Without pre-smoothing the gradients and the colour channels read the converted rows directly.
  const bool smoothing = config.pre_smooth_radius > 0 && smoothed_planes(config) > 0;
  plan.input = cover(smoothing ? plan.smooth_in : cover(plan.grad_in, plan.colour), plan.lbp);
  return plan;
}

}  // namespace

// One strip's stages, in the order compute_strip() runs them, and what they share.
struct ChannelComputer::Strip {
  Strip(const ChannelComputer& owner, ChannelPlanes& out, int y0, int y1)
      : computer(owner), config(owner.config_), kernels(channel_kernels(config.arithmetic)), buffers(*owner.buffers_),
        planes(out), width(planes.width * config.shrink), height(planes.height * config.shrink),
        rows(plan_strip_rows(config, buffers.smooth_done, buffers.grad_done, y0, y1, height)),
        norm_radius(has_gradients(config) ? config.norm_radius : 0), sources(smoothed_planes(config)),
        smoothing(config.pre_smooth_radius > 0 && sources > 0), block_mean(block_mean_multiplier(config.shrink)) {}

  Status read_input(ConvertedRows& source);
  Status pre_smooth();
  void aggregate_colour();
  Status make_gradients();
  Status normalise_magnitude();
  void aggregate_gradients();
  void restore_raw_magnitude();
  void aggregate_lbp();

  const ChannelComputer& computer;
  const ChannelConfig& config;
  const ChannelKernels& kernels;
  Buffers& buffers;
  ChannelPlanes& planes;    // the aggregated channels, whole image
  const int width, height;  // pixels of the image (cropped to multiples of shrink)
  const StripRows rows;
  const int norm_radius;  // of the normalisation filter, 0 without gradients
  const int sources;      // planes the gradients read (smoothed_planes)
  const bool smoothing;   // whether they are pre-smoothed (else read as converted)
  const float block_mean;
  ConvertedImage image;  // the converted rows rows.input, its first row rows.input.begin
  int next_channel = 0;  // the next channel to aggregate into (in ChannelConfig's order)

  int y0() const { return rows.out.begin; }
  int y1() const { return rows.out.end; }
  int cells_w() const { return planes.width; }
  int cell_rows() const { return rows.out.rows() / config.shrink; }
  const float* image_row(const float* plane, int y) const {
    return plane + static_cast<std::ptrdiff_t>(y - rows.input.begin) * image.stride;
  }
  const float* gray_plane() const { return config.color == ColorMode::kGray ? image.colour[0] : image.gray; }
  // Converted plane i of the gradient input: a colour plane, or the grey plane without colour.
  const float* converted_plane(int i) const { return config.color_channels() > 0 ? image.colour[i] : gray_plane(); }
  // Row y of gradient input plane i: pre-smoothed, or converted as it is without smoothing.
  const float* smoothed_row(int i, int y) const {
    return smoothing ? buffers.smooth.row(i, y) : image_row(converted_plane(i), y);
  }
  std::ptrdiff_t smoothed_stride() const { return smoothing ? buffers.stride : image.stride; }
  // The orientation plane holds acos table indices (int32 bits in float memory).
  std::int32_t* acos_index_row(int y) const { return reinterpret_cast<std::int32_t*>(buffers.grad.row(1, y)); }
  // The strip's cells of the next `count` channels (taken in order).
  float* take_channels(int count) {
    float* cells = planes.plane(next_channel) + static_cast<std::ptrdiff_t>(y0() / config.shrink) * cells_w();
    next_channel += count;
    return cells;
  }
  void aggregate(const float* rows_y0, std::ptrdiff_t stride, float* cells) const {
    kernels.aggregate(rows_y0, stride, cells_w(), cell_rows(), config.shrink, block_mean, cells, cells_w());
  }
};

Status ChannelComputer::Strip::read_input(ConvertedRows& source) {
  if (rows.input.empty()) return Status::kOk;
  if (!source.rows(rows.input.begin, rows.input.end, &image)) return Status::kFrameTooLarge;
  return computer.check_source(image);
}

// Drops the pre-smoothed rows no stage reads again, then smooths the new rows' band.
Status ChannelComputer::Strip::pre_smooth() {
  if (!smoothing) return Status::kOk;
  const int first_read = std::min({rows.colour.empty() ? height : rows.colour.begin,
                                   rows.grad_in.empty() ? height : rows.grad_in.begin,
                                   rows.smooth_in.empty() ? height : rows.smooth_in.begin});
  buffers.smooth.drop_rows_before(std::min(first_read, buffers.smooth_done), buffers.smooth_done);
  if (rows.smooth_new.empty()) return Status::kOk;
  const RowSpan& in = rows.smooth_in;
  // The band's top rows above smooth_new are final already: stashed around the filter run.
  if (!buffers.smooth.holds(in.begin, in.end) ||
      !buffers.smooth_stash.keep(buffers.smooth, in.begin, rows.smooth_new.begin))
    return Status::kInternalError;  // cannot happen: the window is sized for a strip's reach
  for (int i = 0; i < sources; ++i)
    kernels.conv_tri(image_row(converted_plane(i), in.begin), image.stride, buffers.smooth.row(i, in.begin),
                     buffers.stride, width, in.rows(), config.pre_smooth_radius, buffers.scratch);
  buffers.smooth_stash.put_back(buffers.smooth);
  buffers.smooth_done = rows.smooth_new.end;
  return Status::kOk;
}

void ChannelComputer::Strip::aggregate_colour() {
  for (int i = 0; i < config.color_channels(); ++i)
    aggregate(smoothed_row(i, y0()), smoothed_stride(), take_channels(1));
}

// Drops the gradient rows the normalisation filter no longer reaches, then makes the new ones.
// The band kernel reads the smoothed rows grad_in around them, so no final row is spoiled.
Status ChannelComputer::Strip::make_gradients() {
  if (!has_gradients(config)) return Status::kOk;
  const int first_read = std::max(0, y0() - norm_radius);
  buffers.grad.drop_rows_before(std::min(first_read, buffers.grad_done), buffers.grad_done);
  const RowSpan& fresh = rows.grad_new;
  if (fresh.empty()) return Status::kOk;
  if (!buffers.grad.holds(fresh.begin, fresh.end))
    return Status::kInternalError;  // cannot happen: the window is sized for a strip's reach
  const float* source[3] = {nullptr, nullptr, nullptr};
  for (int i = 0; i < sources; ++i) source[i] = smoothed_row(i, fresh.begin);
  const bool above = fresh.begin > 0, below = fresh.end < height;
  float* mag = buffers.grad.row(0, fresh.begin);
  if (config.orient_bins > 0)
    kernels.grad_mag_band_acos_index(source, sources, smoothed_stride(), width, fresh.rows(), above, below, mag,
                                     acos_index_row(fresh.begin), buffers.stride);
  else
    kernels.grad_mag_band(source, sources, smoothed_stride(), width, fresh.rows(), above, below, mag, nullptr,
                          buffers.stride);
  buffers.grad_done = fresh.end;
  return Status::kOk;
}

// M = M / (S + c) on the strip's rows, S the triangle filter of the raw M rows [y0 - norm,
// y1 + norm). The next strip's S reads this strip's last `norm` raw rows again: they are kept
// aside (raw_mag) and put back once the normalised rows are aggregated.
Status ChannelComputer::Strip::normalise_magnitude() {
  if (norm_radius == 0) return Status::kOk;
  const RowSpan filtered = rows.out.widened(norm_radius, height);
  kernels.conv_tri(buffers.grad.row(0, filtered.begin), buffers.stride, buffers.norm, buffers.stride, width,
                   filtered.rows(), norm_radius, buffers.scratch);
  if (!buffers.raw_mag.keep(buffers.grad, std::max(y0(), y1() - norm_radius), y1()))
    return Status::kInternalError;  // cannot happen: the stash holds norm rows (plane 0 only)
  const float* s_y0 = buffers.norm + static_cast<std::ptrdiff_t>(y0() - filtered.begin) * buffers.stride;
  kernels.grad_mag_norm(buffers.grad.row(0, y0()), s_y0, buffers.stride, width, rows.out.rows(), config.norm_const);
  return Status::kOk;
}

void ChannelComputer::Strip::aggregate_gradients() {
  if (!has_gradients(config)) return;
  const float* mag = buffers.grad.row(0, y0());
  if (config.grad_mag) aggregate(mag, buffers.stride, take_channels(1));
  if (config.orient_bins > 0)
    kernels.grad_hist_acos_index(mag, acos_index_row(y0()), buffers.stride, width, rows.out.rows(), config.shrink,
                                 config.orient_bins, take_channels(config.orient_bins), cells_w(),
                                 planes.channel_stride);
}

void ChannelComputer::Strip::restore_raw_magnitude() {
  if (norm_radius > 0) buffers.raw_mag.put_back(buffers.grad);
}

// The LBP codes of the strip's rows (in the norm plane's memory when there is one: S is used by then).
void ChannelComputer::Strip::aggregate_lbp() {
  if (!config.lbp) return;
  const RowSpan& in = rows.lbp;
  kernels.lbp(image_row(gray_plane(), in.begin), image.stride, width, in.rows(), buffers.lbp, buffers.stride);
  aggregate(buffers.lbp + static_cast<std::ptrdiff_t>(y0() - in.begin) * buffers.stride, buffers.stride,
            take_channels(1));
}

// Output cell rows [y0, y1) / shrink of every channel; strips come in top-down order.
Status ChannelComputer::compute_strip(ConvertedRows& source, ChannelPlanes& planes, int y0, int y1) {
  Strip strip(*this, planes, y0, y1);
  if (const Status s = strip.read_input(source); s != Status::kOk) return s;
  if (const Status s = strip.pre_smooth(); s != Status::kOk) return s;
  strip.aggregate_colour();
  if (const Status s = strip.make_gradients(); s != Status::kOk) return s;
  if (const Status s = strip.normalise_magnitude(); s != Status::kOk) return s;
  strip.aggregate_gradients();
  strip.restore_raw_magnitude();
  strip.aggregate_lbp();
  return Status::kOk;
}

}  // namespace ubd
