// NEON gradient magnitude and orientation: 4 pixels of a row at a time, the border columns
// included (one-sided differences through per-lane scales), so that only planes narrower
// than 5 pixels go through the scalar span (simd/scalar/grad_mag.cpp, the definition).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no fused multiply-add), "strictly greater" selection with the first plane
// winning ties, rsqrt/rcp from the reference tables (channel_approx.h), the same clamp,
// truncating conversion of the acos index, and a sign flip (exact, like the scalar
// negation) when Gy is negative.
//
// Speed (as the x86 kernels): one unsigned comparison tells whether a vector needs the
// general rsqrt/rcp emulation (a sum of squares is +0, positive, +inf or NaN; inf/NaN never
// occur in image data), otherwise neither table lookup needs its special-case checks nor
// the acos index its clamp; the angles of a row are looked up after the row
// (scalar::grad_mag_angles_from_indices) from the indices the vector pass leaves there.
#include "simd/neon/fp_contract_off.h"  // first: see there

#include <arm_neon.h>

#include "simd/neon/channel_approx.h"
#include "simd/neon/channel_kernels_neon.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::neon {
namespace {

// Which neighbours the 4 lanes of a vector have: all (interior), none on the left of lane 0
// (vector at x = 0), none on the right of lane 3 (vector ending at x = width - 1).
enum class Edge { kInterior, kLeft, kRight };

struct Row {
  const float* const* planes;
  std::ptrdiff_t offset;    // of the row's pixel 0 in every plane
  std::ptrdiff_t up, down;  // offsets of the rows above / below (0 at the border)
  float32x4_t gy_scale;
};

struct Winner {
  float32x4_t gx, gy, m2;
};

// I[x+1] - I[x-1], the missing neighbour at a border being the pixel itself.
template <Edge kEdge>
inline float32x4_t horizontal_difference(const float* p) {
  if (kEdge == Edge::kLeft) {
    const float32x4_t v = vld1q_f32(p);
    const float32x4_t first = vdupq_lane_f32(vget_low_f32(v), 0);
    return vsubq_f32(vld1q_f32(p + 1), vextq_f32(first, v, 3));  // - (p0 p0 p1 p2)
  }
  if (kEdge == Edge::kRight) {
    const float32x4_t v = vld1q_f32(p);
    const float32x4_t last = vdupq_lane_f32(vget_high_f32(v), 1);
    return vsubq_f32(vextq_f32(v, last, 1), vld1q_f32(p - 1));  // (p1 p2 p3 p3) - ...
  }
  return vsubq_f32(vld1q_f32(p + 1), vld1q_f32(p - 1));
}

// The plane with the largest Gx^2 + Gy^2 at pixels [x, x + 4); kPlanes = 0: plane_count.
template <Edge kEdge, int kPlanes>
inline Winner strongest(const Row& r, int plane_count, int x, float32x4_t gx_scale) {
  const int n = kPlanes > 0 ? kPlanes : plane_count;
  Winner w;
  for (int c = 0; c < n; ++c) {
    const float* p = r.planes[c] + r.offset + x;
    const float32x4_t gx = vmulq_f32(horizontal_difference<kEdge>(p), gx_scale);
    const float32x4_t gy = vmulq_f32(vsubq_f32(vld1q_f32(p + r.down), vld1q_f32(p + r.up)), r.gy_scale);
    const float32x4_t m2 = vaddq_f32(vmulq_f32(gx, gx), vmulq_f32(gy, gy));
    if (c == 0) {
      w = {gx, gy, m2};
    } else {
      const uint32x4_t wins = vcgtq_f32(m2, w.m2);
      w.gx = vbslq_f32(wins, gx, w.gx);
      w.gy = vbslq_f32(wins, gy, w.gy);
      w.m2 = vbslq_f32(wins, m2, w.m2);  // (vmaxq would return a NaN m2, the blend keeps w.m2)
    }
  }
  return w;
}

struct Finish {
  const std::uint32_t* rcp_table;
  const std::uint32_t* rsqrt_table;
  float32x4_t max_inv = vdupq_n_f32(1e10f);
  float32x4_t steps = vdupq_n_f32(static_cast<float>(kAcosTableSteps));
  uint32x4_t sign_mask = vdupq_n_u32(0x80000000u);
};

// (int)(Gx / |G| * 10000 with the sign of Gy xor-ed in), the acos table index.
inline int32x4_t acos_index(const Winner& w, float32x4_t inv, const Finish& f) {
  const float32x4_t c = vmulq_f32(vmulq_f32(w.gx, inv), f.steps);
  const float32x4_t flipped = vreinterpretq_f32_u32(
      veorq_u32(vreinterpretq_u32_f32(c), vandq_u32(vreinterpretq_u32_f32(w.gy), f.sign_mask)));
  return vcvtq_s32_f32(flipped);  // truncation, as (int) in scalar
}

// Magnitude stored at mag, acos index (as float bits, not yet the angle) at ori when not null.
inline void finish(const Winner& w, const Finish& f, float* mag, float* ori) {
  const uint32x4_t u = vreinterpretq_u32_f32(w.m2);
  if (any_lane(vcgeq_u32(u, vdupq_n_u32(0x7f800000u)))) {
    // inf / NaN somewhere: the general emulation, as scalar, and a clamped index so that a
    // NaN cannot read outside the table.
    float32x4_t inv = reference_rsqrt4(w.m2, f.rsqrt_table);
    inv = vbslq_f32(vcltq_f32(inv, f.max_inv), inv, f.max_inv);
    vst1q_f32(mag, reference_rcp4(inv, f.rcp_table));
    if (ori != nullptr) {
      const int32x4_t index =
          vminq_s32(vmaxq_s32(acos_index(w, inv, f), vdupq_n_s32(-kAcosTableSpan)), vdupq_n_s32(kAcosTableSpan - 1));
      vst1q_f32(ori, vreinterpretq_f32_s32(index));
    }
    return;
  }
  // reference_rsqrt4's table path for a positive normal input; +0 and denormals (rsqrt
  // +inf) are replaced by the 1e10 clamp below.
  const uint32x4_t tiny = vcltq_u32(u, vdupq_n_u32(0x00800000u));
  const int32x4_t unbiased = vsubq_s32(vreinterpretq_s32_u32(vshrq_n_u32(u, 23)), vdupq_n_s32(127));
  const int32x4_t parity = vandq_s32(unbiased, vdupq_n_s32(1));
  const int32x4_t k = vorrq_s32(vshlq_n_s32(parity, 12),
                                vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(u, 11), vdupq_n_u32(0xfff))));
  const int32x4_t half = vshrq_n_s32(vsubq_s32(unbiased, parity), 1);
  float32x4_t inv = vreinterpretq_f32_u32(
      vsubq_u32(lookup4(f.rsqrt_table, k), vreinterpretq_u32_s32(vshlq_n_s32(half, 23))));
  // min(inv, 1e10) == the scalar clamp for a non-NaN inv.
  inv = vbslq_f32(tiny, f.max_inv, vminq_f32(inv, f.max_inv));
  // inv is in [2^-64, 1e10]: normal, with a normal reciprocal (rcp's fast path).
  const uint32x4_t v = vreinterpretq_u32_f32(inv);
  const uint32x4_t t = lookup4(f.rcp_table, vreinterpretq_s32_u32(vandq_u32(vshrq_n_u32(v, 11), vdupq_n_u32(0xfff))));
  const uint32x4_t shift = vsubq_u32(vandq_u32(v, vdupq_n_u32(0x7f800000u)), vdupq_n_u32(127u << 23));
  vst1q_f32(mag, vreinterpretq_f32_u32(vsubq_u32(t, shift)));
  // |Gx| * inv <= 1 + 2^-11 here, so the index is within the table without a clamp.
  if (ori != nullptr) vst1q_f32(ori, vreinterpretq_f32_s32(acos_index(w, inv, f)));
}

template <Edge kEdge, int kPlanes>
inline void pixels(const Row& r, int plane_count, int x, float32x4_t gx_scale, const Finish& f, float* mag_row,
                   float* ori_row) {
  finish(strongest<kEdge, kPlanes>(r, plane_count, x, gx_scale), f, mag_row + x,
         ori_row != nullptr ? ori_row + x : nullptr);
}

// Rows of a plane at least 5 pixels wide.
template <int kPlanes>
void rows(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
          float* ori, std::ptrdiff_t dst_stride) {
  Finish f;
  f.rcp_table = rcp_mantissa_table();
  f.rsqrt_table = rsqrt_mantissa_table();
  const float32x4_t half = vdupq_n_f32(0.5f);
  const float left_lanes[4] = {1.0f, 0.5f, 0.5f, 0.5f}, right_lanes[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  const float32x4_t left_scale = vld1q_f32(left_lanes), right_scale = vld1q_f32(right_lanes);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    Row r;
    r.planes = planes;
    r.offset = y * src_stride;
    r.up = y > 0 ? -src_stride : 0;
    r.down = y < height - 1 ? src_stride : 0;
    r.gy_scale = vdupq_n_f32(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
    pixels<Edge::kLeft, kPlanes>(r, plane_count, 0, left_scale, f, mag_row, ori_row);
    // Interior vectors from x = 4 while a whole one fits before the right-edge vector at
    // width - 4, which covers the rest (it may recompute a few pixels, with the same result).
    for (int x = 4; x < width - 4; x += 4) {
      pixels<Edge::kInterior, kPlanes>(r, plane_count, x, half, f, mag_row, ori_row);
    }
    pixels<Edge::kRight, kPlanes>(r, plane_count, width - 4, right_scale, f, mag_row, ori_row);
    if (ori_row != nullptr) scalar::grad_mag_angles_from_indices(ori_row, 0, width);
  }
}

}  // namespace

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  if (width < 5 || plane_count < 1) {
    scalar::grad_mag(planes, plane_count, src_stride, width, height, mag, ori, dst_stride);
    return;
  }
  if (plane_count == 3)
    rows<3>(planes, plane_count, src_stride, width, height, mag, ori, dst_stride);
  else if (plane_count == 1)
    rows<1>(planes, plane_count, src_stride, width, height, mag, ori, dst_stride);
  else
    rows<0>(planes, plane_count, src_stride, width, height, mag, ori, dst_stride);
}

}  // namespace ubd::neon
