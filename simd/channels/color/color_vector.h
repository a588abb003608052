// Colour conversion written once for every ISA: interleaved 8-bit pixels -> grey, and ->
// L, U, V planes, Pixels::kVectors * kLanes pixels per step; the row tail is one more masked
// step where the lanes have masked stores (AVX-512), else the scalar span. Layouts other
// than 1..4 bytes per pixel with the components inside the pixel go to scalar. Bound per
// ISA by color_<isa>.cpp.
//
// Bit-exact with simd/channels/color/gray_scalar.cpp and luv_scalar.cpp: the same
// pre-scaled weights, the products summed left to right as in the scalar expressions (no
// FMA: include simd/lanes/fp_contract_off.h first), the cube-root table
// read at the truncated index, and the reciprocal given by the caller: the reference's
// (simd/channels/approx/approx_vector.h) or, portable arithmetic, the correctly rounded 1 / d.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "simd/channel_kernels.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::color_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// The policies: L, simd/lanes/lanes_<isa>.h; Pixels, simd/channels/color/pixel_bytes_<isa>.h:
//   static constexpr int kVectors;  explicit Pixels(PixelLayout);
//   void load(const std::uint8_t* row, int x, int width, V r[kVectors], V g[kVectors], V b[kVectors]) const;
//       // pixels [x, x + kVectors * kLanes) of the row, each component as kVectors vectors
//   void load_first(const std::uint8_t* row, int x, int n, V r[1], V g[1], V b[1]) const;  (kMaskedTail)
//       // pixels [x, x + n), 0 < n < kLanes; the other lanes hold black pixels

inline bool vector_layout(PixelLayout layout) {
  const int bpp = layout.bytes_per_pixel;
  return bpp >= 1 && bpp <= 4 && layout.r < bpp && layout.g < bpp && layout.b < bpp;
}

// Runs convert(r, g, b, out) over every pixel vector of the image and writes its kOutputs
// results to the planes; scalar_span(row, x_begin, x_end, out_rows) finishes a row.
template <class L, class Pixels, int kOutputs, class Convert, class ScalarSpan>
void convert_rows(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
                  float* const (&planes)[kOutputs], std::ptrdiff_t dst_stride, const Convert& convert,
                  const ScalarSpan& scalar_span) {
  using V = typename L::V;
  constexpr int kStep = Pixels::kVectors * L::kLanes;
  const Pixels pixels(layout);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* out[kOutputs];
    for (int k = 0; k < kOutputs; ++k) out[k] = planes[k] + y * dst_stride;
    int x = 0;
    for (; x + kStep <= width; x += kStep) {
      V r[Pixels::kVectors], g[Pixels::kVectors], b[Pixels::kVectors];
      pixels.load(row, x, width, r, g, b);
      for (int h = 0; h < Pixels::kVectors; ++h) {
        V result[kOutputs];
        convert(r[h], g[h], b[h], result);
        for (int k = 0; k < kOutputs; ++k) L::store(out[k] + x + h * L::kLanes, result[k]);
      }
    }
    if constexpr (L::kMaskedTail) {
      if (x < width) {
        V r[1], g[1], b[1], result[kOutputs];
        pixels.load_first(row, x, width - x, r, g, b);
        convert(r[0], g[0], b[0], result);
        for (int k = 0; k < kOutputs; ++k) L::store_first(out[k] + x, result[k], width - x);
      }
    } else {
      scalar_span(row, x, width, out);
    }
  }
}

// Grey in [0,1]: the rgbConvert weights; grey input (1 byte per pixel) is only scaled.
template <class L>
struct GrayConvert {
  using V = typename L::V;
  static constexpr float kNorm = 1.0f / 255;
  bool grey_input;
  V norm = L::splat(kNorm);
  V wr = L::splat(0.2989360213f * kNorm), wg = L::splat(0.5870430745f * kNorm), wb = L::splat(0.1140209043f * kNorm);

  void operator()(V r, V g, V b, V (&out)[1]) const {
    out[0] = grey_input ? L::mul(r, norm) : L::add(L::add(L::mul(wr, r), L::mul(wg, g)), L::mul(wb, b));
  }
};

template <class L, class Pixels>
void gray(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* dst,
          std::ptrdiff_t dst_stride) {
  if (!vector_layout(layout)) {
    scalar::gray(src, src_stride, layout, width, height, dst, dst_stride);
    return;
  }
  const GrayConvert<L> convert{layout.bytes_per_pixel == 1};
  float* const planes[1] = {dst};
  convert_rows<L, Pixels, 1>(src, src_stride, layout, width, height, planes, dst_stride, convert,
                             [layout](const std::uint8_t* row, int x_begin, int x_end, float* const* out) {
                               scalar::gray_span(row, layout, x_begin, x_end, out[0]);
                             });
}

// L, U, V with the constants exactly as simd/channels/color/luv_scalar.cpp forms them
// (float arithmetic). Reciprocal: the 1 / (X + 15Y + 3Z) of the arithmetic; the
// denominator lies in [1e-35, 20] (X, Y, Z are >= 0 and at most ~1.1), a normal input with
// a normal reciprocal.
template <class L, class Reciprocal>
struct LuvConvert {
  using V = typename L::V;
  static constexpr float kNorm = 1.0f / 255;
  static constexpr float kLuvScale = 1.0f / 270;
  static constexpr float kUn = 0.197833f, kVn = 0.468331f;
  Reciprocal reciprocal;
  const float* cube_root = luv_cube_root_table();
  V xr = L::splat(0.430574f * kNorm), xg = L::splat(0.341550f * kNorm), xb = L::splat(0.178325f * kNorm);
  V yr = L::splat(0.222015f * kNorm), yg = L::splat(0.706655f * kNorm), yb = L::splat(0.071330f * kNorm);
  V zr = L::splat(0.020183f * kNorm), zg = L::splat(0.129553f * kNorm), zb = L::splat(0.939180f * kNorm);
  V u_offset = L::splat(13 * kUn), v_offset = L::splat(13 * kVn);
  V min_u = L::splat(-88 * kLuvScale), min_v = L::splat(-134 * kLuvScale);
  V steps = L::splat(1024.0f), tiny = L::splat(1e-35f);
  V c15 = L::splat(15.0f), c3 = L::splat(3.0f), c52 = L::splat(52.0f), c117 = L::splat(117.0f);

  void operator()(V r, V g, V b, V (&out)[3]) const {
    const V cx = L::add(L::add(L::mul(xr, r), L::mul(xg, g)), L::mul(xb, b));
    const V cy = L::add(L::add(L::mul(yr, r), L::mul(yg, g)), L::mul(yb, b));
    const V cz = L::add(L::add(L::mul(zr, r), L::mul(zg, g)), L::mul(zb, b));
    const V lum = L::lookup(cube_root, L::truncate(L::mul(cy, steps)));
    const V den = L::add(cx, L::add(tiny, L::add(L::mul(c15, cy), L::mul(c3, cz))));
    const V inv = reciprocal(den);
    out[0] = lum;
    out[1] = L::sub(L::mul(lum, L::sub(L::mul(L::mul(c52, cx), inv), u_offset)), min_u);
    out[2] = L::sub(L::mul(lum, L::sub(L::mul(L::mul(c117, cy), inv), v_offset)), min_v);
  }
};

// The portable arithmetic's reciprocal: correctly rounded.
template <class L>
struct CorrectlyRoundedRcp {
  typename L::V operator()(typename L::V x) const { return L::div(L::splat(1.0f), x); }
};

// kPortable selects the arithmetic (simd/arithmetic.h): Reciprocal for the reference one,
// CorrectlyRoundedRcp for the portable one.
template <class L, class Pixels, class Reciprocal, bool kPortable>
void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  if (!vector_layout(layout)) {
    (kPortable ? scalar::portable::luv : scalar::luv)(src, src_stride, layout, width, height, l, u, v, dst_stride);
    return;
  }
  using Rcp = std::conditional_t<kPortable, CorrectlyRoundedRcp<L>, Reciprocal>;
  const LuvConvert<L, Rcp> convert{};
  float* const planes[3] = {l, u, v};
  convert_rows<L, Pixels, 3>(src, src_stride, layout, width, height, planes, dst_stride, convert,
                             [layout](const std::uint8_t* row, int x_begin, int x_end, float* const* out) {
                               (kPortable ? scalar::portable::luv_span : scalar::luv_span)(row, layout, x_begin, x_end,
                                                                                           out[0], out[1], out[2]);
                             });
}

}  // namespace
}  // namespace ubd::color_vector
