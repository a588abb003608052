// Gradient magnitude and orientation for the vector ISAs: one schedule, instantiated by the
// SSE4.1, AVX2, AVX-512 and NEON grad_mag.cpp files with their lane type. Include it after the ISA's
// fp_contract_off.h (no FMA contraction), and only from those files.
//
// kLanes pixels of a row at a time, the border columns included (one-sided differences
// through per-lane scales), so that only planes narrower than kLanes + 1 pixels go through
// the scalar kernel. Rows follow simd/channels/gradient/grad_mag_rows.h (whole planes and bands alike).
//
// Equal to simd/channels/gradient/grad_mag_scalar.cpp (the specification) bit for bit: the same differences,
// the same products and sums in the same order, "strictly greater" selection with the first
// plane winning ties, rsqrt/rcp equal to the reference tables (reference arithmetic) or
// correctly rounded sqrt and division (portable arithmetic, kPortable), the same clamp,
// truncating conversion of the acos index, and a sign flip (exact, like the scalar negation)
// when Gy is negative.
//
// Speed: a sum of squares is +0, positive, +inf or NaN, so one unsigned comparison tells
// whether a vector needs the general rsqrt/rcp emulation (inf/NaN: never in image data);
// otherwise 1/|G| is clamped to a normal number and neither function needs its
// special-case checks, nor the acos index its clamp. The acos lookups of a row are done
// after the row by plain loads (scalar::grad_mag_angles_from_indices): the vector pass
// leaves the integer indices in the orientation row. On the AVX2 machine measured (AMD Zen
// 5) an in-loop vector gather made the 640x480 kernel 15% slower, in-loop scalar loads
// through a stack buffer 15-20% slower (store-to-load forwarding of the index vector).
// grad_mag_band_acos_index keeps the indices (its caller, grad_hist_acos_index, does the
// lookups while it reads them).
//
// The lane policy L provides (V: float vector, I: int32 vector, M: lane mask):
//   static constexpr int kLanes;
//   static V load(const float*);  static void store(float*, V);  (unaligned)
//   static void store_index(std::int32_t*, I);    // unaligned
//   static V splat(float);  static V sub(V, V);  static V mul(V, V);  static V add(V, V);
//   static V min(V, V);     // a non-NaN result for a non-NaN first operand
//   static M greater(V a, V b);  static M less(V a, V b);  // ordered: false with a NaN
//   static V select(M m, V if_set, V if_clear);
//   static V keep_larger(V candidate, V best, M candidate_wins);  // == select(wins, candidate, best)
//   static V previous_or_self(V v);  // lanes v0, v0, v1, .., v[kLanes-2]
//   static V next_or_self(V v);      // lanes v1, .., v[kLanes-1], v[kLanes-1]
//   static I truncate(V);            // (int) conversion, toward zero
//   static V xor_sign_of(V v, V s);  // v with the sign bit of s xor-ed in
//   static I clamp(I, int lo, int hi);
//   using Approx = ...;  static Approx approx();   // rcp/rsqrt state, fetched once per call
//   static bool any_inf_or_nan(V m2);              // m2 >= 0 or NaN: bits >= 0x7f800000
//   static M below_smallest_normal(V m2);          // +0 or denormal (m2 not negative)
//   static V reference_rsqrt(V, const Approx&);    // reference_rsqrt, every input
//   static V reference_rcp(V, const Approx&);      // reference_rcp, every input
//   static V rsqrt_positive_normal(V, const Approx&);  // reference_rsqrt where positive normal
//   static V rcp_positive_normal(V, const Approx&);  // reference_rcp for positive x in [2^-64, 1e10]
//   static V sqrt(V);  static V div(V, V);   // correctly rounded (portable arithmetic)
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/channels/gradient/grad_mag_rows.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::grad_mag_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

// Which neighbours the lanes of a vector have: all (interior), none on the left of lane 0
// (vector at x = 0), none on the right of the last lane (vector ending at x = width - 1).
enum class Edge { kInterior, kLeft, kRight };

template <class L>
struct Row {
  using V = typename L::V;
  const float* const* planes;
  grad_mag_rows::RowRule rule;
  V gy_scale;
};

template <class L>
struct Winner {
  typename L::V gx, gy, m2;
};

template <class L>
struct Finish {
  using V = typename L::V;
  typename L::Approx approx = L::approx();
  V max_inv = L::splat(1e10f);   // 1/|G| clamp: flat pixels get |G| = 1e-10
  V min_mag = L::splat(1e-10f);  // the same clamp on the portable |G|
  V steps = L::splat(static_cast<float>(kAcosTableSteps));
};

// The horizontal difference I[x+1] - I[x-1] with the border rule (I[1] - I[0] at x = 0,
// I[w-1] - I[w-2] at x = w-1: the missing neighbour is the pixel itself).
template <class L, Edge kEdge>
inline typename L::V horizontal_difference(const float* p) {
  if (kEdge == Edge::kLeft) return L::sub(L::load(p + 1), L::previous_or_self(L::load(p)));
  if (kEdge == Edge::kRight) return L::sub(L::next_or_self(L::load(p)), L::load(p - 1));
  return L::sub(L::load(p + 1), L::load(p - 1));
}

// The plane with the largest Gx^2 + Gy^2 at pixels [x, x + kLanes); kPlanes = 0: plane_count.
template <class L, Edge kEdge, int kPlanes>
inline Winner<L> strongest(const Row<L>& r, int plane_count, int x, typename L::V gx_scale) {
  using V = typename L::V;
  const int n = kPlanes > 0 ? kPlanes : plane_count;
  Winner<L> w;
  for (int c = 0; c < n; ++c) {
    const float* p = r.planes[c] + r.rule.offset + x;
    const V gx = L::mul(horizontal_difference<L, kEdge>(p), gx_scale);
    const V gy = L::mul(L::sub(L::load(p + r.rule.down), L::load(p + r.rule.up)), r.gy_scale);
    const V m2 = L::add(L::mul(gx, gx), L::mul(gy, gy));
    if (c == 0) {
      w = {gx, gy, m2};
    } else {
      const auto wins = L::greater(m2, w.m2);
      w.gx = L::select(wins, gx, w.gx);
      w.gy = L::select(wins, gy, w.gy);
      w.m2 = L::keep_larger(m2, w.m2, wins);
    }
  }
  return w;
}

// (int)(Gx / |G| * 10000 with the sign of Gy xor-ed in), the acos table index.
template <class L>
inline auto acos_index(const Winner<L>& w, typename L::V inv, const Finish<L>& f) {
  return L::truncate(L::xor_sign_of(L::mul(L::mul(w.gx, inv), f.steps), w.gy));
}

// Magnitude stored at mag, acos index (not yet the angle) at index when not null.
template <class L>
inline void finish(const Winner<L>& w, const Finish<L>& f, float* mag, std::int32_t* index) {
  using V = typename L::V;
  if (L::any_inf_or_nan(w.m2)) {
    // The general emulation, as scalar, and a clamped index so that a NaN cannot read
    // outside the table.
    V inv = L::reference_rsqrt(w.m2, f.approx);
    inv = L::select(L::less(inv, f.max_inv), inv, f.max_inv);
    L::store(mag, L::reference_rcp(inv, f.approx));
    if (index != nullptr) L::store_index(index, L::clamp(acos_index(w, inv, f), -kAcosTableSpan, kAcosTableSpan - 1));
    return;
  }
  // +0 and denormals: rsqrt is +inf, replaced by the clamp 1e10; otherwise min(inv, 1e10)
  // is the scalar clamp (inv is not NaN).
  const V inv = L::select(L::below_smallest_normal(w.m2), f.max_inv,
                          L::min(L::rsqrt_positive_normal(w.m2, f.approx), f.max_inv));
  // inv is in [2^-64, 1e10]: normal, with a normal reciprocal (rcp's fast path).
  L::store(mag, L::rcp_positive_normal(inv, f.approx));
  // |Gx| * inv <= 1 + 2^-11 here, so the index is within the table without a clamp.
  if (index != nullptr) L::store_index(index, acos_index(w, inv, f));
}

// finish() in portable arithmetic: |G| = max(sqrt(m2), 1e-10) (a NaN root gives 1e-10, as the
// scalar comparison) and the index (int)((Gx * 10000) / |G|). For finite m2, |G| >= |Gx| keeps
// the index within the table (simd/channels/gradient/grad_mag_scalar.cpp); inf/NaN input gets the scalar clamp.
template <class L>
inline void finish_portable(const Winner<L>& w, const Finish<L>& f, float* mag, std::int32_t* index) {
  using V = typename L::V;
  const V root = L::sqrt(w.m2);
  const V m = L::select(L::greater(root, f.min_mag), root, f.min_mag);
  L::store(mag, m);
  if (index == nullptr) return;
  auto i = L::truncate(L::xor_sign_of(L::div(L::mul(w.gx, f.steps), m), w.gy));
  if (L::any_inf_or_nan(w.m2)) i = L::clamp(i, -kAcosTableSpan, kAcosTableSpan - 1);
  L::store_index(index, i);
}

template <class L, bool kPortable, Edge kEdge, int kPlanes>
inline void pixels(const Row<L>& r, int plane_count, int x, typename L::V gx_scale, const Finish<L>& f, float* mag_row,
                   std::int32_t* index_row) {
  const Winner<L> w = strongest<L, kEdge, kPlanes>(r, plane_count, x, gx_scale);
  std::int32_t* index = index_row != nullptr ? index_row + x : nullptr;
  if (kPortable) finish_portable(w, f, mag_row + x, index);
  else finish(w, f, mag_row + x, index);
}

// Rows of a band at least kLanes + 1 pixels wide; orientation as angles (ori), as acos
// indices (acos_index) or not at all (both null).
template <class L, bool kPortable, int kPlanes>
void band_rows(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
               bool row_above, bool row_below, float* mag, float* ori, std::int32_t* acos_index,
               std::ptrdiff_t dst_stride) {
  using V = typename L::V;
  constexpr int n = L::kLanes;
  const Finish<L> f;
  float left_lanes[n], right_lanes[n];  // per-lane Gx scales of the border vectors
  for (int i = 0; i < n; ++i) left_lanes[i] = right_lanes[i] = 0.5f;
  left_lanes[0] = right_lanes[n - 1] = 1.0f;
  const V half = L::splat(0.5f), left_scale = L::load(left_lanes), right_scale = L::load(right_lanes);
  for (int y = 0; y < rows; ++y) {
    float* mag_row = mag + y * dst_stride;
    float* ori_row = ori != nullptr ? ori + y * dst_stride : nullptr;
    // Angles: the indices go to the angle row first, replaced by the angles after the row.
    std::int32_t* index_row = acos_index != nullptr ? acos_index + y * dst_stride
                              : ori_row != nullptr  ? reinterpret_cast<std::int32_t*>(ori_row)
                                                    : nullptr;
    Row<L> r;
    r.planes = planes;
    r.rule = grad_mag_rows::row_rule(y, rows, row_above, row_below, src_stride);
    r.gy_scale = L::splat(r.rule.gy_scale);
    pixels<L, kPortable, Edge::kLeft, kPlanes>(r, plane_count, 0, left_scale, f, mag_row, index_row);
    // Interior vectors from x = kLanes while a whole one fits before the right-edge vector at
    // width - kLanes, which covers the rest (it may recompute a few pixels, with the same result).
    for (int x = n; x < width - n; x += n)
      pixels<L, kPortable, Edge::kInterior, kPlanes>(r, plane_count, x, half, f, mag_row, index_row);
    pixels<L, kPortable, Edge::kRight, kPlanes>(r, plane_count, width - n, right_scale, f, mag_row, index_row);
    if (ori_row != nullptr) scalar::grad_mag_angles_from_indices(ori_row, 0, width);
  }
}

template <class L, bool kPortable>
void band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows, bool row_above,
          bool row_below, float* mag, float* ori, std::int32_t* acos_index, std::ptrdiff_t dst_stride) {
  // The usual stacks (LUV, grey) get a fixed plane loop.
  if (plane_count == 3)
    band_rows<L, kPortable, 3>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori, acos_index,
                               dst_stride);
  else if (plane_count == 1)
    band_rows<L, kPortable, 1>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori, acos_index,
                               dst_stride);
  else
    band_rows<L, kPortable, 0>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori, acos_index,
                               dst_stride);
}

template <class L>
bool vector_path(int width, int plane_count) {
  return width >= L::kLanes + 1 && plane_count >= 1;
}

// kPortable: the portable arithmetic's kernel (scalar::portable's twin), else the reference's.
template <class L, bool kPortable = false>
void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride) {
  if (!vector_path<L>(width, plane_count)) {
    if (kPortable)
      scalar::portable::grad_mag_band(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori,
                                      dst_stride);
    else
      scalar::grad_mag_band(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori, dst_stride);
    return;
  }
  band<L, kPortable>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, ori, nullptr, dst_stride);
}

template <class L, bool kPortable = false>
void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride) {
  if (!vector_path<L>(width, plane_count)) {
    if (kPortable)
      scalar::portable::grad_mag_band_acos_index(planes, plane_count, src_stride, width, rows, row_above, row_below,
                                                 mag, acos_index, dst_stride);
    else
      scalar::grad_mag_band_acos_index(planes, plane_count, src_stride, width, rows, row_above, row_below, mag,
                                       acos_index, dst_stride);
    return;
  }
  band<L, kPortable>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, nullptr, acos_index,
                     dst_stride);
}

// The whole plane: a band with no neighbour rows.
template <class L, bool kPortable = false>
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
              float* ori, std::ptrdiff_t dst_stride) {
  grad_mag_band<L, kPortable>(planes, plane_count, src_stride, width, height, false, false, mag, ori, dst_stride);
}

}  // namespace
}  // namespace ubd::grad_mag_vector
