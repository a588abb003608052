// SSE4.1 RGB -> LUV, 4 pixels at a time (scalar span for the row tail and for layouts of
// more than 4 bytes per pixel).
//
// Equal to scalar bit for bit: the same pre-scaled matrix constants, products summed left
// to right as in the scalar expression (no FMA), the cube-root table read at the
// truncated (int)(Y * 1024), the reciprocal equal to the reference tables
// (simd/channels/approx/approx_sse41.h: rcpps only where checked to agree) and U, V in the scalar order.
#include "simd/lanes/fp_contract_off_sse41.h"  // first: see there

#include <smmintrin.h>

#include "simd/channels/approx/approx_sse41.h"
#include "simd/channels/table/channel_kernels_sse41.h"
#include "simd/channels/color/pixel_bytes_sse41.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::sse41 {
namespace {

// reference_rcp4 for the LUV denominator X + (1e-35 + (15Y + 3Z)): X, Y, Z are >= 0 and at
// most ~1.1, so it lies in [1e-35, 20], where the input and its reciprocal are normal and
// reference_rcp4's special-case test can never fire.
inline __m128 rcp_of_denominator(__m128 x, const Approx& a) {
  if (a.hardware) return _mm_rcp_ps(x);
  const __m128i u = _mm_castps_si128(x);
  const __m128i t = lookup4(a.rcp, _mm_and_si128(_mm_srli_epi32(u, 11), _mm_set1_epi32(0xfff)));
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m128i shift = _mm_sub_epi32(_mm_and_si128(u, _mm_set1_epi32(0x7f800000)), _mm_set1_epi32(127 << 23));
  return _mm_castsi128_ps(_mm_sub_epi32(t, shift));
}

// 1/den: the reference's reciprocal, or (portable) the correctly rounded quotient.
template <bool kPortable>
inline __m128 reciprocal(__m128 den, const Approx& a) {
  return kPortable ? _mm_div_ps(_mm_set1_ps(1.0f), den) : rcp_of_denominator(den, a);
}

template <bool kPortable>
void luv_rows(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
              float* l, float* u, float* v, std::ptrdiff_t dst_stride) {
  const int bpp = layout.bytes_per_pixel;
  if (bpp < 1 || bpp > 4 || layout.r >= bpp || layout.g >= bpp || layout.b >= bpp) {
    (kPortable ? scalar::portable::luv : scalar::luv)(src, src_stride, layout, width, height, l, u, v, dst_stride);
    return;
  }
  // The constants exactly as simd/channels/color/luv_scalar.cpp forms them (float arithmetic).
  constexpr float kNorm = 1.0f / 255;
  constexpr float kLuvScale = 1.0f / 270;
  const float un = 0.197833f, vn = 0.468331f;
  const __m128 xr = _mm_set1_ps(0.430574f * kNorm), xg = _mm_set1_ps(0.341550f * kNorm),
               xb = _mm_set1_ps(0.178325f * kNorm);
  const __m128 yr = _mm_set1_ps(0.222015f * kNorm), yg = _mm_set1_ps(0.706655f * kNorm),
               yb = _mm_set1_ps(0.071330f * kNorm);
  const __m128 zr = _mm_set1_ps(0.020183f * kNorm), zg = _mm_set1_ps(0.129553f * kNorm),
               zb = _mm_set1_ps(0.939180f * kNorm);
  const __m128 u_offset = _mm_set1_ps(13 * un), v_offset = _mm_set1_ps(13 * vn);
  const __m128 min_u = _mm_set1_ps(-88 * kLuvScale), min_v = _mm_set1_ps(-134 * kLuvScale);
  const __m128 steps = _mm_set1_ps(1024.0f), tiny = _mm_set1_ps(1e-35f);
  const __m128 c15 = _mm_set1_ps(15.0f), c3 = _mm_set1_ps(3.0f), c52 = _mm_set1_ps(52.0f),
               c117 = _mm_set1_ps(117.0f);
  const __m128i mr = component_mask(bpp, layout.r), mg = component_mask(bpp, layout.g),
                mb = component_mask(bpp, layout.b);
  const float* table = luv_cube_root_table();
  const Approx approx = approx_state();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* lr = l + y * dst_stride;
    float* ur = u + y * dst_stride;
    float* vr = v + y * dst_stride;
    int x = 0;
    for (; x + 4 <= width; x += 4) {
      const __m128i px = load_4_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp, bpp);
      const __m128 r = component(px, mr), g = component(px, mg), b = component(px, mb);
      const __m128 cx = _mm_add_ps(_mm_add_ps(_mm_mul_ps(xr, r), _mm_mul_ps(xg, g)), _mm_mul_ps(xb, b));
      const __m128 cy = _mm_add_ps(_mm_add_ps(_mm_mul_ps(yr, r), _mm_mul_ps(yg, g)), _mm_mul_ps(yb, b));
      const __m128 cz = _mm_add_ps(_mm_add_ps(_mm_mul_ps(zr, r), _mm_mul_ps(zg, g)), _mm_mul_ps(zb, b));
      const __m128 lum = lookup4(table, _mm_cvttps_epi32(_mm_mul_ps(cy, steps)));
      const __m128 den =
          _mm_add_ps(cx, _mm_add_ps(tiny, _mm_add_ps(_mm_mul_ps(c15, cy), _mm_mul_ps(c3, cz))));
      const __m128 inv = reciprocal<kPortable>(den, approx);
      _mm_storeu_ps(lr + x, lum);
      _mm_storeu_ps(ur + x, _mm_sub_ps(_mm_mul_ps(lum, _mm_sub_ps(_mm_mul_ps(_mm_mul_ps(c52, cx), inv), u_offset)), min_u));
      _mm_storeu_ps(vr + x, _mm_sub_ps(_mm_mul_ps(lum, _mm_sub_ps(_mm_mul_ps(_mm_mul_ps(c117, cy), inv), v_offset)), min_v));
    }
    (kPortable ? scalar::portable::luv_span : scalar::luv_span)(row, layout, x, width, lr, ur, vr);
  }
}

}  // namespace

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  luv_rows<false>(src, src_stride, layout, width, height, l, u, v, dst_stride);
}

namespace portable {

void luv(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
         float* u, float* v, std::ptrdiff_t dst_stride) {
  luv_rows<true>(src, src_stride, layout, width, height, l, u, v, dst_stride);
}

}  // namespace portable

}  // namespace ubd::sse41
