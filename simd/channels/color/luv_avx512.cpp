// AVX-512 RGB -> LUV, 16 pixels at a time; the row tail is one more masked vector (masked
// byte loads and float stores: nothing outside the row is read or written). Layouts of
// more than 4 bytes per pixel go to scalar.
//
// Equal to scalar bit for bit, as the AVX2 kernel: the same pre-scaled matrix constants,
// products summed left to right as in the scalar expression (no FMA), the cube-root table
// gathered at the truncated (int)(Y * 1024), the reciprocal equal to the reference tables
// (simd/channels/approx/approx_avx512.h: rcpps only where checked to agree) and U, V in the scalar order.
// Masked-off tail lanes compute black pixels, whose results are never stored.
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/approx/approx_avx512.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/intrinsics_avx512.h"
#include "simd/channels/color/pixel_bytes_avx512.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::avx512 {
namespace {

// The constants exactly as simd/channels/color/luv_scalar.cpp forms them (float arithmetic).
struct LuvConstants {
  static constexpr float kNorm = 1.0f / 255;
  static constexpr float kLuvScale = 1.0f / 270;
  static constexpr float kUn = 0.197833f, kVn = 0.468331f;
  __m512 xr = _mm512_set1_ps(0.430574f * kNorm), xg = _mm512_set1_ps(0.341550f * kNorm),
         xb = _mm512_set1_ps(0.178325f * kNorm);
  __m512 yr = _mm512_set1_ps(0.222015f * kNorm), yg = _mm512_set1_ps(0.706655f * kNorm),
         yb = _mm512_set1_ps(0.071330f * kNorm);
  __m512 zr = _mm512_set1_ps(0.020183f * kNorm), zg = _mm512_set1_ps(0.129553f * kNorm),
         zb = _mm512_set1_ps(0.939180f * kNorm);
  __m512 u_offset = _mm512_set1_ps(13 * kUn), v_offset = _mm512_set1_ps(13 * kVn);
  __m512 min_u = _mm512_set1_ps(-88 * kLuvScale), min_v = _mm512_set1_ps(-134 * kLuvScale);
  __m512 steps = _mm512_set1_ps(1024.0f), tiny = _mm512_set1_ps(1e-35f);
  __m512 c15 = _mm512_set1_ps(15.0f), c3 = _mm512_set1_ps(3.0f), c52 = _mm512_set1_ps(52.0f),
         c117 = _mm512_set1_ps(117.0f);
};

struct LuvPixels {
  __m512 l, u, v;
};

// The LUV denominator X + (1e-35 + (15Y + 3Z)) lies in [1e-35, 20] (X, Y, Z >= 0 and at most
// ~1.1): a normal input with a normal reciprocal, rcp's fast path without its checks.
// Portable arithmetic: the correctly rounded 1 / den instead.
template <bool kPortable>
inline LuvPixels luv16(__m512 r, __m512 g, __m512 b, const LuvConstants& k, const float* table, const Approx& a) {
  const __m512 cx = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(k.xr, r), _mm512_mul_ps(k.xg, g)), _mm512_mul_ps(k.xb, b));
  const __m512 cy = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(k.yr, r), _mm512_mul_ps(k.yg, g)), _mm512_mul_ps(k.yb, b));
  const __m512 cz = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(k.zr, r), _mm512_mul_ps(k.zg, g)), _mm512_mul_ps(k.zb, b));
  const __m512 lum = _mm512_i32gather_ps(_mm512_cvttps_epi32(_mm512_mul_ps(cy, k.steps)), table, 4);
  const __m512 den =
      _mm512_add_ps(cx, _mm512_add_ps(k.tiny, _mm512_add_ps(_mm512_mul_ps(k.c15, cy), _mm512_mul_ps(k.c3, cz))));
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 inv = kPortable ? _mm512_div_ps(one, den) : rcp_positive_normal16(den, a);
  LuvPixels p;
  p.l = lum;
  p.u = _mm512_sub_ps(_mm512_mul_ps(lum, _mm512_sub_ps(_mm512_mul_ps(_mm512_mul_ps(k.c52, cx), inv), k.u_offset)), k.min_u);
  p.v = _mm512_sub_ps(_mm512_mul_ps(lum, _mm512_sub_ps(_mm512_mul_ps(_mm512_mul_ps(k.c117, cy), inv), k.v_offset)), k.min_v);
  return p;
}

template <bool kPortable>
void luv_rows(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
              float* l, float* u, float* v, std::ptrdiff_t dst_stride) {
  const int bpp = layout.bytes_per_pixel;
  if (bpp < 1 || bpp > 4 || layout.r >= bpp || layout.g >= bpp || layout.b >= bpp) {
    (kPortable ? scalar::portable::luv : scalar::luv)(src, src_stride, layout, width, height, l, u, v, dst_stride);
    return;
  }
  const LuvConstants k;
  const PixelBytes16 pixels(bpp);
  const __m512i mr = pixels.component_mask(layout.r), mg = pixels.component_mask(layout.g),
                mb = pixels.component_mask(layout.b);
  const float* table = luv_cube_root_table();
  const Approx approx = approx_state();
  const int plain_load_pixels = (64 + bpp - 1) / bpp;  // pixels holding the 64 bytes of a plain load
  const int tail = width % 16;
  const __mmask16 tail_lanes = static_cast<__mmask16>((1u << tail) - 1);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* lr = l + y * dst_stride;
    float* ur = u + y * dst_stride;
    float* vr = v + y * dst_stride;
    int x = 0;
    for (; x + 16 <= width; x += 16) {
      const std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * bpp;
      // A masked load measured slower than a plain one (48 bytes crossing cache lines).
      const __m512i px = x + plain_load_pixels <= width ? pixels.load_within(p) : pixels.load_first(p, 16);
      const LuvPixels o = luv16<kPortable>(component(px, mr), component(px, mg), component(px, mb), k, table, approx);
      _mm512_storeu_ps(lr + x, o.l);
      _mm512_storeu_ps(ur + x, o.u);
      _mm512_storeu_ps(vr + x, o.v);
    }
    if (tail != 0) {
      const __m512i px = pixels.load_first(row + static_cast<std::ptrdiff_t>(x) * bpp, tail);
      const LuvPixels o = luv16<kPortable>(component(px, mr), component(px, mg), component(px, mb), k, table, approx);
      _mm512_mask_storeu_ps(lr + x, tail_lanes, o.l);
      _mm512_mask_storeu_ps(ur + x, tail_lanes, o.u);
      _mm512_mask_storeu_ps(vr + x, tail_lanes, o.v);
    }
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

}  // namespace ubd::avx512
