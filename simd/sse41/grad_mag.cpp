// SSE4.1 gradient magnitude and orientation: 4 pixels of a row at a time, the border
// columns included (one-sided differences through per-lane scales), so that only planes
// narrower than 5 pixels go through the scalar span (simd/scalar/grad_mag.cpp, the
// definition).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no FMA), "strictly greater" selection with the first plane winning ties,
// rsqrt/rcp equal to the reference tables (channel_approx.h), the same clamp, truncating
// conversion of the acos index, and a sign flip (exact, like the scalar negation) when Gy
// is negative.
//
// Speed (as the AVX2 kernel): one unsigned comparison tells whether a vector needs the
// general rsqrt/rcp emulation (a sum of squares is +0, positive, +inf or NaN; inf/NaN
// never occur in image data), otherwise neither function needs its special-case checks
// nor the acos index its clamp; the angles of a row are looked up after the row
// (scalar::grad_mag_angles_from_indices) from the indices the vector pass leaves there.
#include "simd/sse41/fp_contract_off.h"  // first: see there

#include <smmintrin.h>

#include "simd/sse41/channel_approx.h"
#include "simd/sse41/channel_kernels_sse41.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::sse41 {
namespace {

// Which neighbours the 4 lanes of a vector have: all (interior), none on the left of lane 0
// (vector at x = 0), none on the right of lane 3 (vector ending at x = width - 1).
enum class Edge { kInterior, kLeft, kRight };

struct Row {
  const float* const* planes;
  std::ptrdiff_t offset;    // of the row's pixel 0 in every plane
  std::ptrdiff_t up, down;  // offsets of the rows above / below (0 at the border)
  __m128 gy_scale;
};

struct Winner {
  __m128 gx, gy, m2;
};

// I[x+1] - I[x-1], the missing neighbour at a border being the pixel itself.
template <Edge kEdge>
inline __m128 horizontal_difference(const float* p) {
  if (kEdge == Edge::kLeft) {
    const __m128 v = _mm_loadu_ps(p);
    return _mm_sub_ps(_mm_loadu_ps(p + 1), _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 0, 0)));
  }
  if (kEdge == Edge::kRight) {
    const __m128 v = _mm_loadu_ps(p);
    return _mm_sub_ps(_mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 2, 1)), _mm_loadu_ps(p - 1));
  }
  return _mm_sub_ps(_mm_loadu_ps(p + 1), _mm_loadu_ps(p - 1));
}

// The plane with the largest Gx^2 + Gy^2 at pixels [x, x + 4); kPlanes = 0: plane_count.
template <Edge kEdge, int kPlanes>
inline Winner strongest(const Row& r, int plane_count, int x, __m128 gx_scale) {
  const int n = kPlanes > 0 ? kPlanes : plane_count;
  Winner w;
  for (int c = 0; c < n; ++c) {
    const float* p = r.planes[c] + r.offset + x;
    const __m128 gx = _mm_mul_ps(horizontal_difference<kEdge>(p), gx_scale);
    const __m128 gy = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(p + r.down), _mm_loadu_ps(p + r.up)), r.gy_scale);
    const __m128 m2 = _mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy));
    if (c == 0) {
      w = {gx, gy, m2};
    } else {
      const __m128 wins = _mm_cmpgt_ps(m2, w.m2);
      w.gx = _mm_blendv_ps(w.gx, gx, wins);
      w.gy = _mm_blendv_ps(w.gy, gy, wins);
      w.m2 = _mm_max_ps(m2, w.m2);  // == the blend: m2 if strictly greater, else (also NaN) w.m2
    }
  }
  return w;
}

struct Finish {
  Approx approx;
  __m128 max_inv = _mm_set1_ps(1e10f);
  __m128 steps = _mm_set1_ps(static_cast<float>(kAcosTableSteps));
  __m128 sign_mask = _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u)));
};

// (int)(Gx / |G| * 10000 with the sign of Gy xor-ed in), the acos table index.
inline __m128i acos_index(const Winner& w, __m128 inv, const Finish& f) {
  const __m128 c = _mm_mul_ps(_mm_mul_ps(w.gx, inv), f.steps);
  return _mm_cvttps_epi32(_mm_xor_ps(c, _mm_and_ps(w.gy, f.sign_mask)));
}

// Magnitude stored at mag, acos index (not yet the angle) at ori when not null.
inline void finish(const Winner& w, const Finish& f, float* mag, float* ori) {
  const __m128i u = _mm_castps_si128(w.m2);
  const __m128i special = _mm_cmpeq_epi32(_mm_max_epu32(u, _mm_set1_epi32(0x7f800000)), u);
  if (!_mm_testz_si128(special, special)) {
    // inf / NaN somewhere: the general emulation, as scalar, and a clamped index so that a
    // NaN cannot read outside the table.
    __m128 inv = reference_rsqrt4(w.m2, f.approx);
    inv = _mm_blendv_ps(f.max_inv, inv, _mm_cmplt_ps(inv, f.max_inv));
    _mm_storeu_ps(mag, reference_rcp4(inv, f.approx));
    if (ori != nullptr) {
      const __m128i index = _mm_min_epi32(_mm_max_epi32(acos_index(w, inv, f), _mm_set1_epi32(-kAcosTableSpan)),
                                          _mm_set1_epi32(kAcosTableSpan - 1));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(ori), index);
    }
    return;
  }
  // +0 and denormals: rsqrt is +inf, clamped to 1e10 (the blend below).
  const __m128 tiny = _mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(0x00800000), u));
  __m128 inv;
  if (f.approx.hardware) {
    inv = _mm_rsqrt_ps(w.m2);
  } else {
    // reference_rsqrt4's table path for a positive normal input (tiny lanes are replaced).
    const __m128i unbiased = _mm_sub_epi32(_mm_srli_epi32(u, 23), _mm_set1_epi32(127));
    const __m128i parity = _mm_and_si128(unbiased, _mm_set1_epi32(1));
    const __m128i k =
        _mm_or_si128(_mm_slli_epi32(parity, 12), _mm_and_si128(_mm_srli_epi32(u, 11), _mm_set1_epi32(0xfff)));
    const __m128i half = _mm_srai_epi32(_mm_sub_epi32(unbiased, parity), 1);
    inv = _mm_castsi128_ps(_mm_sub_epi32(lookup4(f.approx.rsqrt, k), _mm_slli_epi32(half, 23)));
  }
  // min(inv, 1e10) == the scalar clamp for a non-NaN inv.
  inv = _mm_blendv_ps(_mm_min_ps(inv, f.max_inv), f.max_inv, tiny);
  // inv is in [2^-64, 1e10]: normal, with a normal reciprocal (rcp's fast path).
  if (f.approx.hardware) {
    _mm_storeu_ps(mag, _mm_rcp_ps(inv));
  } else {
    const __m128i v = _mm_castps_si128(inv);
    const __m128i t = lookup4(f.approx.rcp, _mm_and_si128(_mm_srli_epi32(v, 11), _mm_set1_epi32(0xfff)));
    const __m128i shift = _mm_sub_epi32(_mm_and_si128(v, _mm_set1_epi32(0x7f800000)), _mm_set1_epi32(127 << 23));
    _mm_storeu_ps(mag, _mm_castsi128_ps(_mm_sub_epi32(t, shift)));
  }
  // |Gx| * inv <= 1 + 2^-11 here, so the index is within the table without a clamp.
  if (ori != nullptr) _mm_storeu_si128(reinterpret_cast<__m128i*>(ori), acos_index(w, inv, f));
}

template <Edge kEdge, int kPlanes>
inline void pixels(const Row& r, int plane_count, int x, __m128 gx_scale, const Finish& f, float* mag_row,
                   float* ori_row) {
  finish(strongest<kEdge, kPlanes>(r, plane_count, x, gx_scale), f, mag_row + x,
         ori_row != nullptr ? ori_row + x : nullptr);
}

// Rows of a plane at least 5 pixels wide.
template <int kPlanes>
void rows(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
          float* ori, std::ptrdiff_t dst_stride) {
  Finish f;
  f.approx = approx_state();
  const __m128 half = _mm_set1_ps(0.5f);
  const __m128 left_scale = _mm_setr_ps(1.0f, 0.5f, 0.5f, 0.5f);
  const __m128 right_scale = _mm_setr_ps(0.5f, 0.5f, 0.5f, 1.0f);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    Row r;
    r.planes = planes;
    r.offset = y * src_stride;
    r.up = y > 0 ? -src_stride : 0;
    r.down = y < height - 1 ? src_stride : 0;
    r.gy_scale = _mm_set1_ps(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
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

}  // namespace ubd::sse41
