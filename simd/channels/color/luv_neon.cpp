// NEON RGB -> LUV, 8 pixels per step (two 4-lane halves); scalar span for the row tail
// and for layouts of more than 4 bytes per pixel.
//
// Equal to scalar bit for bit: the same pre-scaled matrix constants, products summed left
// to right as in the scalar expression (no fused multiply-add), the cube-root table read
// at the truncated (int)(Y * 1024), the reciprocal from the reference tables
// (simd/channels/approx/approx_neon.h, not vrecpe) and U, V formed in the scalar order.
#include "simd/lanes/fp_contract_off_neon.h"  // first: see there

#include <arm_neon.h>

#include "simd/channels/approx/approx_neon.h"
#include "simd/channels/table/channel_kernels_neon.h"
#include "simd/channels/color/pixel_bytes_neon.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::neon {
namespace {

// reference_rcp4 for the LUV denominator X + (1e-35 + (15Y + 3Z)): X, Y, Z are >= 0 and at
// most ~1.1, so it lies in [1e-35, 20], where the input and its reciprocal are normal and
// reference_rcp4's special-case test can never fire.
inline float32x4_t rcp_of_denominator(float32x4_t x, const std::uint32_t* table) {
  const uint32x4_t u = vreinterpretq_u32_f32(x);
  const uint32x4_t t = lookup4(table, vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(u, 11), vdupq_n_u32(0xfff))));
  // The table result is for an input in [1, 2): lower its exponent by the input's.
  const uint32x4_t shift = vsubq_u32(vandq_u32(u, vdupq_n_u32(0x7f800000u)), vdupq_n_u32(127u << 23));
  return vreinterpretq_f32_u32(vsubq_u32(t, shift));
}

// 1/den: the reference's reciprocal, or (portable) the correctly rounded quotient: vdivq on
// AArch64; ARMv7 NEON has no division, so there the VFP unit's IEEE division, lane by lane.
template <bool kPortable>
inline float32x4_t reciprocal(float32x4_t den, const std::uint32_t* rcp_table) {
  if (!kPortable) return rcp_of_denominator(den, rcp_table);
#if defined(__aarch64__)
  return vdivq_f32(vdupq_n_f32(1.0f), den);
#else
  float d[4];
  vst1q_f32(d, den);
  for (float& e : d) e = 1.0f / e;
  return vld1q_f32(d);
#endif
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
  const float32x4_t xr = vdupq_n_f32(0.430574f * kNorm), xg = vdupq_n_f32(0.341550f * kNorm),
                    xb = vdupq_n_f32(0.178325f * kNorm);
  const float32x4_t yr = vdupq_n_f32(0.222015f * kNorm), yg = vdupq_n_f32(0.706655f * kNorm),
                    yb = vdupq_n_f32(0.071330f * kNorm);
  const float32x4_t zr = vdupq_n_f32(0.020183f * kNorm), zg = vdupq_n_f32(0.129553f * kNorm),
                    zb = vdupq_n_f32(0.939180f * kNorm);
  const float32x4_t u_offset = vdupq_n_f32(13 * un), v_offset = vdupq_n_f32(13 * vn);
  const float32x4_t min_u = vdupq_n_f32(-88 * kLuvScale), min_v = vdupq_n_f32(-134 * kLuvScale);
  const float32x4_t steps = vdupq_n_f32(1024.0f), tiny = vdupq_n_f32(1e-35f);
  const float32x4_t c15 = vdupq_n_f32(15.0f), c3 = vdupq_n_f32(3.0f), c52 = vdupq_n_f32(52.0f),
                    c117 = vdupq_n_f32(117.0f);
  const float* table = luv_cube_root_table();
  const std::uint32_t* rcp_table = rcp_mantissa_table();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + y * src_stride;
    float* lr = l + y * dst_stride;
    float* ur = u + y * dst_stride;
    float* vr = v + y * dst_stride;
    int x = 0;
    for (; x + 8 <= width; x += 8) {
      const Components8 px = load_8_pixels(row + static_cast<std::ptrdiff_t>(x) * bpp, layout);
      for (int h = 0; h < 2; ++h) {
        const float32x4_t r = px.r[h], g = px.g[h], b = px.b[h];
        const float32x4_t cx = vaddq_f32(vaddq_f32(vmulq_f32(xr, r), vmulq_f32(xg, g)), vmulq_f32(xb, b));
        const float32x4_t cy = vaddq_f32(vaddq_f32(vmulq_f32(yr, r), vmulq_f32(yg, g)), vmulq_f32(yb, b));
        const float32x4_t cz = vaddq_f32(vaddq_f32(vmulq_f32(zr, r), vmulq_f32(zg, g)), vmulq_f32(zb, b));
        const float32x4_t lum = lookup4(table, vcvtq_s32_f32(vmulq_f32(cy, steps)));
        const float32x4_t den = vaddq_f32(cx, vaddq_f32(tiny, vaddq_f32(vmulq_f32(c15, cy), vmulq_f32(c3, cz))));
        const float32x4_t inv = reciprocal<kPortable>(den, rcp_table);
        const int o = x + 4 * h;
        vst1q_f32(lr + o, lum);
        vst1q_f32(ur + o, vsubq_f32(vmulq_f32(lum, vsubq_f32(vmulq_f32(vmulq_f32(c52, cx), inv), u_offset)), min_u));
        vst1q_f32(vr + o, vsubq_f32(vmulq_f32(lum, vsubq_f32(vmulq_f32(vmulq_f32(c117, cy), inv), v_offset)), min_v));
      }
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

}  // namespace ubd::neon
