// RGB (any byte order, any row stride) -> LUV, DESIGN.md section 2.
//
// The arithmetic follows the toolbox's rgbConvertMex step by step in float: the XYZ
// matrix rows are pre-multiplied by 1/255, L comes from a 1025-entry cube-root table
// indexed by (int)(Y * 1024) (so L is quantised in Y, exactly as the reference), and
// U, V are offset by 88/270 and 134/270 so that all three channels fall in ~[0, 1].
// 1/(X + 15Y + 3Z), with the sums in the order of the reference's SSE path, is
//  - reference arithmetic (luv): the reference's approximate reciprocal (reference_rcp), so
//    that the output is the reference's to the bit. The reference takes that path only for
//    images whose pixel count is a multiple of 4; for the others it divides exactly
//    (luv_exact_division below, which the engine then calls);
//  - portable arithmetic (portable::luv): the correctly rounded 1 / d, for every image.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <cmath>

#include "simd/channels/table/channel_scalar.h"
#include "simd/channels/approx/reference_approx.h"

namespace ubd {
namespace {

constexpr double kLabEpsilon = (6.0 / 29) * (6.0 / 29) * (6.0 / 29);  // Y threshold of the cube-root branch
constexpr double kLabKappa = (29.0 / 3) * (29.0 / 3) * (29.0 / 3);    // slope of the linear branch
constexpr float kLuvScale = 1.0f / 270;                               // maps L~[0,100] into ~[0,.37]
constexpr int kTableSteps = 1024;                                     // table resolution in Y

struct CubeRootTable {
  float value[kLuvTableSize];
  CubeRootTable() {
    for (int i = 0; i <= kTableSteps; ++i) {
      const float y = static_cast<float>(i / static_cast<double>(kTableSteps));
      const float l = y > static_cast<float>(kLabEpsilon)
                          ? 116 * static_cast<float>(std::pow(static_cast<double>(y), 1.0 / 3.0)) - 16
                          : y * static_cast<float>(kLabKappa);
      value[i] = l * kLuvScale;
    }
    for (int i = kTableSteps + 1; i < kLuvTableSize; ++i) value[i] = value[i - 1];
  }
};

}  // namespace

const float* luv_cube_root_table() {
  static const CubeRootTable table;  // built once, no heap
  return table.value;
}

namespace scalar {
namespace {

// The reference's RGB -> XYZ of one pixel, its matrix rows pre-scaled from [0,255] to [0,1].
struct Xyz {
  float x, y, z;
};
inline Xyz xyz_of(const std::uint8_t* p, PixelLayout layout) {
  constexpr float kNorm = 1.0f / 255;
  const float xr = 0.430574f * kNorm, xg = 0.341550f * kNorm, xb = 0.178325f * kNorm;
  const float yr = 0.222015f * kNorm, yg = 0.706655f * kNorm, yb = 0.071330f * kNorm;
  const float zr = 0.020183f * kNorm, zg = 0.129553f * kNorm, zb = 0.939180f * kNorm;
  const float r = p[layout.r], g = p[layout.g], b = p[layout.b];
  return Xyz{xr * r + xg * g + xb * b, yr * r + yg * g + yb * b, zr * r + zg * g + zb * b};
}

constexpr float kWhiteU = 0.197833f, kWhiteV = 0.468331f;  // white point chromaticity
constexpr float kMinU = -88 * kLuvScale, kMinV = -134 * kLuvScale;

// 1 / (X + 15Y + 3Z + 1e-35) in the order of the reference's sums: its SSE path with its
// approximate reciprocal (reference) or a correctly rounded one (portable), and its exact
// division path.
float sse_order_reference_inverse(const Xyz& c) {
  return detail::reference_rcp_inline(c.x + (1e-35f + (15 * c.y + 3 * c.z)));
}
float sse_order_exact_inverse(const Xyz& c) { return 1.0f / (c.x + (1e-35f + (15 * c.y + 3 * c.z))); }
float exact_division_inverse(const Xyz& c) { return 1 / (c.x + 15 * c.y + 3 * c.z + 1e-35f); }

// The pixels [x_begin, x_end) of one row; L from the cube-root table at (int)(Y * 1024).
template <float (*inverse)(const Xyz&)>
void luv_pixels(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u, float* v) {
  const float* table = luv_cube_root_table();
  for (int x = x_begin; x < x_end; ++x) {
    const Xyz c = xyz_of(row + static_cast<std::ptrdiff_t>(x) * layout.bytes_per_pixel, layout);
    const float lum = table[static_cast<int>(c.y * kTableSteps)];
    const float inv = inverse(c);
    l[x] = lum;
    u[x] = lum * ((52 * c.x) * inv - 13 * kWhiteU) - kMinU;
    v[x] = lum * ((117 * c.y) * inv - 13 * kWhiteV) - kMinV;
  }
}

template <float (*inverse)(const Xyz&)>
void luv_plane(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
               float* u, float* v, std::ptrdiff_t dst_stride) {
  for (int y = 0; y < height; ++y) {
    const std::ptrdiff_t o = y * dst_stride;
    luv_pixels<inverse>(src + y * src_stride, layout, 0, width, l + o, u + o, v + o);
  }
}

}  // namespace

void luv_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u, float* v) {
  luv_pixels<sse_order_reference_inverse>(row, layout, x_begin, x_end, l, u, v);
}

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  luv_plane<sse_order_reference_inverse>(src, src_stride, layout, width, height, l, u, v, dst_stride);
}

namespace portable {

void luv_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u, float* v) {
  luv_pixels<sse_order_exact_inverse>(row, layout, x_begin, x_end, l, u, v);
}

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  luv_plane<sse_order_exact_inverse>(src, src_stride, layout, width, height, l, u, v, dst_stride);
}

}  // namespace portable

void luv_exact_division_span(const std::uint8_t* row, PixelLayout layout, int x_begin, int x_end, float* l, float* u,
                             float* v) {
  luv_pixels<exact_division_inverse>(row, layout, x_begin, x_end, l, u, v);
}

void luv_exact_division(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
                        float* l, float* u, float* v, std::ptrdiff_t dst_stride) {
  luv_plane<exact_division_inverse>(src, src_stride, layout, width, height, l, u, v, dst_stride);
}

}  // namespace scalar
}  // namespace ubd
