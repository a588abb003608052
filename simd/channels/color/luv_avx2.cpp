// AVX2 RGB -> LUV, 8 pixels at a time (scalar span for the row tail and for layouts of
// more than 4 bytes per pixel).
//
// Equal to scalar bit for bit: the same pre-scaled matrix constants, products summed left
// to right as in the scalar expression (no FMA), the cube-root table gathered at the
// truncated (int)(Y * 1024), the reciprocal equal to the reference tables
// (simd/channels/approx/approx_avx2.h: rcpps only where checked to agree) and U, V in the scalar order.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: see there

#include <immintrin.h>

#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/table/channel_kernels_avx2.h"
#include "simd/channels/color/pixel_bytes_avx2.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx2 {
namespace {

// reference_rcp8 for the LUV denominator X + (1e-35 + (15Y + 3Z)): X, Y, Z are >= 0 and at
// most ~1.1, so it lies in [1e-35, 20], where the input and its reciprocal are normal and
// reference_rcp8's special-case test can never fire.
inline __m256 rcp_of_denominator(__m256 x, const Approx& a) {
  if (a.hardware) return _mm256_rcp_ps(x);
  const __m256i u = _mm256_castps_si256(x);
  const __m256i t = _mm256_i32gather_epi32(a.rcp, _mm256_and_si256(_mm256_srli_epi32(u, 11), _mm256_set1_epi32(0xfff)), 4);
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const __m256i shift = _mm256_sub_epi32(_mm256_and_si256(u, _mm256_set1_epi32(0x7f800000)), _mm256_set1_epi32(127 << 23));
  return _mm256_castsi256_ps(_mm256_sub_epi32(t, shift));
}

// 1/den: the reference's reciprocal, or (portable) the correctly rounded quotient.
template <bool kPortable>
inline __m256 reciprocal(__m256 den, const Approx& a) {
  return kPortable ? _mm256_div_ps(_mm256_set1_ps(1.0f), den) : rcp_of_denominator(den, a);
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
  const __m256 xr = _mm256_set1_ps(0.430574f * kNorm), xg = _mm256_set1_ps(0.341550f * kNorm),
               xb = _mm256_set1_ps(0.178325f * kNorm);
  const __m256 yr = _mm256_set1_ps(0.222015f * kNorm), yg = _mm256_set1_ps(0.706655f * kNorm),
               yb = _mm256_set1_ps(0.071330f * kNorm);
  const __m256 zr = _mm256_set1_ps(0.020183f * kNorm), zg = _mm256_set1_ps(0.129553f * kNorm),
               zb = _mm256_set1_ps(0.939180f * kNorm);
  const __m256 u_offset = _mm256_set1_ps(13 * un), v_offset = _mm256_set1_ps(13 * vn);
  const __m256 min_u = _mm256_set1_ps(-88 * kLuvScale), min_v = _mm256_set1_ps(-134 * kLuvScale);
  const __m256 steps = _mm256_set1_ps(1024.0f), tiny = _mm256_set1_ps(1e-35f);
  const __m256 c15 = _mm256_set1_ps(15.0f), c3 = _mm256_set1_ps(3.0f), c52 = _mm256_set1_ps(52.0f),
               c117 = _mm256_set1_ps(117.0f);
  const __m256i mr = component_mask(bpp, layout.r), mg = component_mask(bpp, layout.g),
                mb = component_mask(bpp, layout.b);
  const float* table = luv_cube_root_table();
  const Approx approx = approx_state();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* lr = l + y * dst_stride;
    float* ur = u + y * dst_stride;
    float* vr = v + y * dst_stride;
    int x = 0;
    for (; x + 8 <= width; x += 8) {
      const __m256i px = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp, bpp);
      const __m256 r = component(px, mr), g = component(px, mg), b = component(px, mb);
      const __m256 cx = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(xr, r), _mm256_mul_ps(xg, g)), _mm256_mul_ps(xb, b));
      const __m256 cy = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(yr, r), _mm256_mul_ps(yg, g)), _mm256_mul_ps(yb, b));
      const __m256 cz = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(zr, r), _mm256_mul_ps(zg, g)), _mm256_mul_ps(zb, b));
      const __m256 lum = _mm256_i32gather_ps(table, _mm256_cvttps_epi32(_mm256_mul_ps(cy, steps)), 4);
      const __m256 den =
          _mm256_add_ps(cx, _mm256_add_ps(tiny, _mm256_add_ps(_mm256_mul_ps(c15, cy), _mm256_mul_ps(c3, cz))));
      const __m256 inv = reciprocal<kPortable>(den, approx);
      _mm256_storeu_ps(lr + x, lum);
      _mm256_storeu_ps(ur + x, _mm256_sub_ps(_mm256_mul_ps(lum, _mm256_sub_ps(_mm256_mul_ps(_mm256_mul_ps(c52, cx), inv), u_offset)), min_u));
      _mm256_storeu_ps(vr + x, _mm256_sub_ps(_mm256_mul_ps(lum, _mm256_sub_ps(_mm256_mul_ps(_mm256_mul_ps(c117, cy), inv), v_offset)), min_v));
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

}  // namespace ubd::avx2
