// Colour conversion of uint8 frames into the channel colour space (ChannelComputer::convert,
// convert_rows) and FrameRows, which converts a frame's rows just ahead of the strips that
// read them.
#include <cstdint>

#include "engine/channels/channels.h"
#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd {
namespace {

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

}  // namespace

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

}  // namespace ubd
