// AVX2 gradient magnitude and orientation: 8 pixels of a row at a time, the border columns
// included (one-sided differences through per-lane scales), so that only planes narrower
// than 9 pixels go through the scalar span (simd/scalar/grad_mag.cpp, the definition).
//
// Equal to scalar bit for bit: the same differences, the same products and sums in the
// same order (no FMA), "strictly greater" selection with the first plane winning ties,
// rsqrt/rcp equal to the reference tables (channel_approx.h), the same clamp, truncating
// conversion of the acos index, and a sign flip (exact, like the scalar negation) when Gy
// is negative.
//
// Speed: a sum of squares is +0, positive, +inf or NaN, so one unsigned comparison tells
// whether a vector needs the general rsqrt/rcp emulation (inf/NaN: never in image data);
// otherwise 1/|G| is clamped to a normal number and neither function needs its special-case
// checks, nor the acos index its clamp. The acos lookups of a row are done after the row
// by plain loads (the vector gather is slower than 8 loads on the CPUs measured): the
// vector pass leaves the integer indices in the orientation row.
#include "simd/avx2/fp_contract_off.h"  // first: see there

#include <immintrin.h>

#include "simd/avx2/channel_approx.h"
#include "simd/avx2/channel_kernels_avx2.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::avx2 {
namespace {

// Which neighbours the 8 lanes of a vector have: all (interior), none on the left of lane 0
// (vector at x = 0), none on the right of lane 7 (vector ending at x = width - 1).
enum class Edge { kInterior, kLeft, kRight };

struct Row {
  const float* const* planes;
  std::ptrdiff_t offset;   // of the row's pixel 0 in every plane
  std::ptrdiff_t up, down;  // offsets of the rows above / below (0 at the border)
  __m256 gy_scale;
};

struct Winner {
  __m256 gx, gy, m2;
};

// The horizontal difference I[x+1] - I[x-1] with the border rule (I[1] - I[0] at x = 0,
// I[w-1] - I[w-2] at x = w-1: the missing neighbour is the pixel itself).
template <Edge kEdge>
inline __m256 horizontal_difference(const float* p) {
  if (kEdge == Edge::kLeft)
    return _mm256_sub_ps(_mm256_loadu_ps(p + 1),
                         _mm256_permutevar8x32_ps(_mm256_loadu_ps(p), _mm256_setr_epi32(0, 0, 1, 2, 3, 4, 5, 6)));
  if (kEdge == Edge::kRight)
    return _mm256_sub_ps(_mm256_permutevar8x32_ps(_mm256_loadu_ps(p), _mm256_setr_epi32(1, 2, 3, 4, 5, 6, 7, 7)),
                         _mm256_loadu_ps(p - 1));
  return _mm256_sub_ps(_mm256_loadu_ps(p + 1), _mm256_loadu_ps(p - 1));
}

// The plane with the largest Gx^2 + Gy^2 at pixels [x, x + 8); kPlanes = 0: plane_count.
template <Edge kEdge, int kPlanes>
inline Winner strongest(const Row& r, int plane_count, int x, __m256 gx_scale) {
  const int n = kPlanes > 0 ? kPlanes : plane_count;
  Winner w;
  for (int c = 0; c < n; ++c) {
    const float* p = r.planes[c] + r.offset + x;
    const __m256 gx = _mm256_mul_ps(horizontal_difference<kEdge>(p), gx_scale);
    const __m256 gy = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(p + r.down), _mm256_loadu_ps(p + r.up)), r.gy_scale);
    const __m256 m2 = _mm256_add_ps(_mm256_mul_ps(gx, gx), _mm256_mul_ps(gy, gy));
    if (c == 0) {
      w = {gx, gy, m2};
    } else {
      const __m256 wins = _mm256_cmp_ps(m2, w.m2, _CMP_GT_OQ);
      w.gx = _mm256_blendv_ps(w.gx, gx, wins);
      w.gy = _mm256_blendv_ps(w.gy, gy, wins);
      w.m2 = _mm256_max_ps(m2, w.m2);  // == the blend: m2 if strictly greater, else (also NaN) w.m2
    }
  }
  return w;
}

struct Finish {
  Approx approx;
  __m256 max_inv = _mm256_set1_ps(1e10f);
  __m256 steps = _mm256_set1_ps(static_cast<float>(kAcosTableSteps));
  __m256 sign_mask = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u)));
};

// (int)(Gx / |G| * 10000 with the sign of Gy xor-ed in), the acos table index.
inline __m256i acos_index(const Winner& w, __m256 inv, const Finish& f) {
  const __m256 c = _mm256_mul_ps(_mm256_mul_ps(w.gx, inv), f.steps);
  return _mm256_cvttps_epi32(_mm256_xor_ps(c, _mm256_and_ps(w.gy, f.sign_mask)));
}

// Magnitude stored at mag, acos index (not yet the angle) at ori when not null.
inline void finish(const Winner& w, const Finish& f, float* mag, float* ori) {
  const __m256i u = _mm256_castps_si256(w.m2);
  const __m256i special = _mm256_cmpeq_epi32(_mm256_max_epu32(u, _mm256_set1_epi32(0x7f800000)), u);
  if (!_mm256_testz_si256(special, special)) {
    // inf / NaN somewhere: the general emulation, as scalar, and a clamped index so that a
    // NaN cannot read outside the table.
    __m256 inv = reference_rsqrt8(w.m2, f.approx);
    inv = _mm256_blendv_ps(f.max_inv, inv, _mm256_cmp_ps(inv, f.max_inv, _CMP_LT_OQ));
    _mm256_storeu_ps(mag, reference_rcp8(inv, f.approx));
    if (ori != nullptr) {
      const __m256i index = _mm256_min_epi32(_mm256_max_epi32(acos_index(w, inv, f), _mm256_set1_epi32(-kAcosTableSpan)),
                                             _mm256_set1_epi32(kAcosTableSpan - 1));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(ori), index);
    }
    return;
  }
  // +0 and denormals: rsqrt is +inf, clamped to 1e10 (the blend below).
  const __m256 tiny = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(0x00800000), u));
  __m256 inv;
  if (f.approx.hardware) {
    inv = _mm256_rsqrt_ps(w.m2);
  } else {
    // reference_rsqrt8's table path for a positive normal input (tiny lanes are replaced).
    const __m256i e = _mm256_srli_epi32(u, 23);
    const __m256i unbiased = _mm256_sub_epi32(e, _mm256_set1_epi32(127));
    const __m256i parity = _mm256_and_si256(unbiased, _mm256_set1_epi32(1));
    const __m256i k = _mm256_or_si256(_mm256_slli_epi32(parity, 12),
                                      _mm256_and_si256(_mm256_srli_epi32(u, 11), _mm256_set1_epi32(0xfff)));
    const __m256i t = _mm256_i32gather_epi32(f.approx.rsqrt, k, 4);
    const __m256i half = _mm256_srai_epi32(_mm256_sub_epi32(unbiased, parity), 1);
    inv = _mm256_castsi256_ps(_mm256_sub_epi32(t, _mm256_slli_epi32(half, 23)));
  }
  // min(inv, 1e10) == the scalar clamp for a non-NaN inv.
  inv = _mm256_blendv_ps(_mm256_min_ps(inv, f.max_inv), f.max_inv, tiny);
  // inv is in [2^-64, 1e10]: normal, with a normal reciprocal (rcp's fast path).
  if (f.approx.hardware) {
    _mm256_storeu_ps(mag, _mm256_rcp_ps(inv));
  } else {
    const __m256i v = _mm256_castps_si256(inv);
    const __m256i t = _mm256_i32gather_epi32(f.approx.rcp, _mm256_and_si256(_mm256_srli_epi32(v, 11), _mm256_set1_epi32(0xfff)), 4);
    const __m256i shift = _mm256_sub_epi32(_mm256_and_si256(v, _mm256_set1_epi32(0x7f800000)), _mm256_set1_epi32(127 << 23));
    _mm256_storeu_ps(mag, _mm256_castsi256_ps(_mm256_sub_epi32(t, shift)));
  }
  // |Gx| * inv <= 1 + 2^-11 here, so the index is within the table without a clamp.
  if (ori != nullptr) _mm256_storeu_si256(reinterpret_cast<__m256i*>(ori), acos_index(w, inv, f));
}

template <Edge kEdge, int kPlanes>
inline void pixels(const Row& r, int plane_count, int x, __m256 gx_scale, const Finish& f, float* mag_row,
                   float* ori_row) {
  finish(strongest<kEdge, kPlanes>(r, plane_count, x, gx_scale), f, mag_row + x,
         ori_row != nullptr ? ori_row + x : nullptr);
}

// Rows of a plane at least 9 pixels wide.
template <int kPlanes>
void rows(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
          float* ori, std::ptrdiff_t dst_stride) {
  Finish f;
  f.approx = approx_state();
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 left_scale = _mm256_setr_ps(1.0f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f);
  const __m256 right_scale = _mm256_setr_ps(0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 1.0f);
  for (int y = 0; y < height; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    Row r;
    r.planes = planes;
    r.offset = y * src_stride;
    r.up = y > 0 ? -src_stride : 0;
    r.down = y < height - 1 ? src_stride : 0;
    r.gy_scale = _mm256_set1_ps(height == 1 ? 0.0f : (y > 0 && y < height - 1) ? 0.5f : 1.0f);
    pixels<Edge::kLeft, kPlanes>(r, plane_count, 0, left_scale, f, mag_row, ori_row);
    // Interior vectors from x = 8 while a whole one fits before the right-edge vector at
    // width - 8, which covers the rest (it may recompute a few pixels, with the same result).
    for (int x = 8; x < width - 8; x += 8) {
      pixels<Edge::kInterior, kPlanes>(r, plane_count, x, half, f, mag_row, ori_row);
    }
    pixels<Edge::kRight, kPlanes>(r, plane_count, width - 8, right_scale, f, mag_row, ori_row);
    if (ori_row != nullptr) scalar::grad_mag_angles_from_indices(ori_row, 0, width);
  }
}

}  // namespace

void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
              float* mag, float* ori, std::ptrdiff_t dst_stride) {
  if (width < 9 || plane_count < 1) {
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

}  // namespace ubd::avx2
