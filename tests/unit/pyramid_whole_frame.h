// The references the strip, streaming and scale-1/2 tests hold the engine to, bit for bit:
// the straightforward whole-frame channel computation (every kernel on whole planes, in
// chnsCompute's order: what ChannelComputer did before it worked in strips), the frame's
// conversion, and whole-plane resampling of a converted image (as chnsPyramid resamples
// its exact levels' images). The callers pass the scalar kernels (the specification), so
// the engine on any ISA is checked against the scalar results, not only against its own
// kernels in another schedule. Also the inputs those tests share: a textured frame, and the
// pyramid's rounding of pixels to cells.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/channels/channel_planes.h"
#include "engine/channels/channels.h"
#include "simd/channel_kernels.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/test_data.h"

namespace ubd::test {

// A frame of gradients and noise (seeded by its size): every channel has structure at every scale.
inline RgbImage textured_image(int width, int height) {
  RgbImage img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<std::size_t>(width) * height * 3);
  std::mt19937 rng(width * 31 + height);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint8_t>((i / 3 % width * 2 + i / 3 / width * 3 + rng() % 40) % 256);
  return img;
}

// Pixels -> cells, rounded as the pyramid rounds its level sizes and padding.
inline int round_cells(double pixels, int shrink) { return static_cast<int>(std::round(pixels / shrink)); }

// The converted frame as whole planes: ChannelComputer::convert with the scalar kernels
// (the active ISA is put back after it).
struct Converted {
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;
  std::vector<float> colour[3];
  std::vector<float> gray;
  ConvertedImage view() const {
    ConvertedImage v;
    for (int i = 0; i < 3; ++i) v.colour[i] = colour[i].empty() ? nullptr : colour[i].data();
    v.gray = gray.empty() ? nullptr : gray.data();
    v.width = width;
    v.height = height;
    v.stride = stride;
    return v;
  }
};

inline Converted convert(const ImageView& frame, const ChannelConfig& c) {
  Converted out;
  out.width = frame.width;
  out.height = frame.height;
  out.stride = frame.width + 3;  // a stride that is not the width
  const std::size_t n = static_cast<std::size_t>(out.stride) * frame.height;
  float* colour[3] = {nullptr, nullptr, nullptr};
  for (int i = 0; i < c.color_channels(); ++i) {
    out.colour[i].assign(n, 0.0f);
    colour[i] = out.colour[i].data();
  }
  if (ChannelComputer::needs_gray_plane(c)) out.gray.assign(n, 0.0f);
  const RestoreIsa restore;
  force_isa(Isa::Scalar);
  ChannelComputer::convert(frame, c, colour, out.gray.empty() ? nullptr : out.gray.data(), out.stride);
  return out;
}

// The whole-frame computation with kernels k: what ChannelComputer did before it worked in strips.
inline std::vector<float> whole_frame_channels(const ChannelKernels& k, const ChannelConfig& c,
                                               const ConvertedImage& image) {
  const int shrink = c.shrink;
  const int w = image.width - image.width % shrink, h = image.height - image.height % shrink;
  const int cells_w = w / shrink, cells_h = h / shrink;
  const std::size_t cells = static_cast<std::size_t>(cells_w) * cells_h;
  const std::ptrdiff_t stride = w;
  const std::size_t plane = static_cast<std::size_t>(w) * h;
  const bool gradients = c.grad_mag || c.orient_bins > 0;
  const float* gray = c.color == ColorMode::kGray ? image.colour[0] : image.gray;
  float mean = 1.0f;
  mean /= static_cast<float>(shrink);
  mean /= static_cast<float>(1 + 1e-6);
  mean /= static_cast<float>(shrink);

  std::vector<float> out(cells * c.channel_count());
  std::vector<float> scratch(conv_tri_scratch_floats(w, h));
  const int sources = c.color_channels() > 0 ? c.color_channels() : (gradients ? 1 : 0);
  std::vector<float> smooth[3];
  const float* source[3] = {nullptr, nullptr, nullptr};
  std::ptrdiff_t source_stride = image.stride;
  for (int i = 0; i < sources; ++i) {
    const float* raw = c.color_channels() > 0 ? image.colour[i] : gray;
    if (c.pre_smooth_radius > 0) {
      smooth[i].assign(plane, 0.0f);
      k.conv_tri(raw, image.stride, smooth[i].data(), stride, w, h, c.pre_smooth_radius, scratch.data());
      source[i] = smooth[i].data();
      source_stride = stride;
    } else {
      source[i] = raw;
    }
  }
  int ch = 0;
  for (int i = 0; i < c.color_channels(); ++i, ++ch)
    k.aggregate(source[i], source_stride, cells_w, cells_h, shrink, mean, out.data() + ch * cells, cells_w);
  std::vector<float> mag(plane), ori(plane), norm(plane);
  if (gradients) {
    k.grad_mag(source, sources, source_stride, w, h, mag.data(), ori.data(), stride);
    if (c.norm_radius > 0) {
      k.conv_tri(mag.data(), stride, norm.data(), stride, w, h, c.norm_radius, scratch.data());
      k.grad_mag_norm(mag.data(), norm.data(), stride, w, h, c.norm_const);
    }
  }
  if (c.grad_mag) k.aggregate(mag.data(), stride, cells_w, cells_h, shrink, mean, out.data() + ch++ * cells, cells_w);
  if (c.orient_bins > 0) {
    k.grad_hist(mag.data(), ori.data(), stride, w, h, shrink, c.orient_bins, out.data() + ch * cells, cells_w, cells);
    ch += c.orient_bins;
  }
  if (c.lbp) {
    std::vector<float> codes(plane);
    k.lbp(gray, image.stride, w, h, codes.data(), stride);
    k.aggregate(codes.data(), stride, cells_w, cells_h, shrink, mean, out.data() + ch++ * cells, cells_w);
  }
  return out;
}

// Every plane of `from` resampled whole to w x h with kernels k (ratio 1 / (1 + 1e-6), as chnsPyramid).
inline Converted resample_whole(const ChannelKernels& k, const test::Converted& from, int w, int h) {
  std::vector<int> xb(w + 1), yb(h + 1);
  std::vector<int> xi(resample_axis_capacity(from.width, w)), yi(resample_axis_capacity(from.height, h));
  std::vector<float> xw(xi.size()), yw(yi.size());
  ResampleAxis ax, ay;
  build_resample_axis(from.width, w, xb.data(), xi.data(), xw.data(), &ax);
  build_resample_axis(from.height, h, yb.data(), yi.data(), yw.data(), &ay);
  std::vector<float> scratch(resample_scratch_floats(ax, ay));
  Converted out;
  out.width = w;
  out.height = h;
  out.stride = w;
  const float ratio = 1.0f / static_cast<float>(1 + 1e-6);
  auto one = [&](const std::vector<float>& src, std::vector<float>* dst) {
    if (src.empty()) return;
    dst->assign(static_cast<std::size_t>(w) * h, 0.0f);
    k.resample(src.data(), from.stride, dst->data(), w, ax, ay, ratio, scratch.data());
  };
  for (int i = 0; i < 3; ++i) one(from.colour[i], &out.colour[i]);
  one(from.gray, &out.gray);
  return out;
}

// Elements of channel `ch` of a pyramid level whose interior differs (bitwise) from
// `channels` (whole-frame channels, cols x rows cells each) post-smoothed with k.conv_tri.
inline int differing_after_post_smoothing(const ChannelKernels& k, const std::vector<float>& channels, int ch, int cols,
                                          int rows, int radius, const ConstChannelPlanes& level, int pad_h, int pad_w) {
  const std::size_t cells = static_cast<std::size_t>(rows) * cols;
  std::vector<float> smoothed(cells), scratch(conv_tri_scratch_floats(cols, rows));
  k.conv_tri(channels.data() + ch * cells, cols, smoothed.data(), cols, cols, rows, radius, scratch.data());
  int differ = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      const float a = level.at(ch, pad_h + y, pad_w + x), b = smoothed[static_cast<std::size_t>(y) * cols + x];
      differ += std::memcmp(&a, &b, sizeof(float)) != 0;
    }
  return differ;
}

// A pyramid level (interior within pad_h x pad_w cells of padding) holds, channel for channel,
// the whole-frame channels of `image` with kernels k, post-smoothed as the level is; `what`
// names the level in failures.
inline void expect_level_equals_whole_frame(const ChannelKernels& k, const ChannelConfig& c,
                                            const ConvertedImage& image, const ConstChannelPlanes& level, int pad_h,
                                            int pad_w, const std::string& what) {
  const int rows = level.height - 2 * pad_h, cols = level.width - 2 * pad_w;
  const std::vector<float> channels = whole_frame_channels(k, c, image);
  const std::size_t cells = static_cast<std::size_t>(rows) * cols;
  ASSERT_EQ(channels.size(), cells * level.channels) << what;
  for (int ch = 0; ch < level.channels; ++ch) {
    const int differ = differing_after_post_smoothing(k, channels, ch, cols, rows, c.post_smooth_radius, level, pad_h,
                                                      pad_w);
    EXPECT_EQ(differ, 0) << what << " channel " << ch;
  }
}

}  // namespace ubd::test
