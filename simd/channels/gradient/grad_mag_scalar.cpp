// Gradient magnitude and orientation (the toolbox's gradMag, colour rule "max over channels").
//
// Gx = (I[x+1] - I[x-1]) / 2 inside, I[1] - I[0] and I[w-1] - I[w-2] at the borders (0 for a
// one-pixel-wide plane); Gy likewise along columns (in a band of rows whose neighbour rows
// exist, central differences there too: simd/channels/gradient/grad_mag_rows.h). Each pixel keeps the (Gx, Gy) of the
// plane with the largest Gx^2 + Gy^2, the first plane on ties. As in the reference,
// q = min(rsqrt(Gx^2 + Gy^2), 1e10) with its approximate rsqrt (reference_rsqrt), the
// magnitude is its approximate reciprocal of q (so a flat pixel gets 1e-10), and the
// orientation comes from the toolbox's acos table at index (int)(Gx * q * 10000), negated
// when Gy is negative, which folds the angle into [0, pi).
// Portable arithmetic (portable::grad_mag*) takes the correctly rounded |G| = sqrt(Gx^2 + Gy^2)
// instead, raised to 1e-10 (the reference's clamp: flat pixels get the same magnitude), and
// the index (int)((Gx * 10000) / |G|) with a correctly rounded division. |G| >= |Gx| (the
// rounded sum of squares is at least Gx^2, and sqrt(Gx^2) rounds back to |Gx|), so the
// index stays within [-10000, 10000] for finite input.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "simd/channels/gradient/grad_mag_rows.h"
#include "simd/channels/table/channel_scalar.h"
#include "simd/channels/approx/reference_approx.h"

namespace ubd {
namespace {

constexpr float kPi = 3.14159265f;             // the reference's PI (float)
constexpr float kMaxInverseMagnitude = 1e10f;  // 1/|G| clamp: flat pixels get |G| = 1e-10
constexpr float kMinMagnitude = 1e-10f;        // the same clamp, for the portable |G|

struct AcosTable {
  float value[2 * kAcosTableSpan];
  AcosTable() {
    float* centre = value + kAcosTableSpan;
    for (int i = -kAcosTableSpan; i < -kAcosTableSteps; ++i) centre[i] = kPi;
    for (int i = -kAcosTableSteps; i < kAcosTableSteps; ++i)
      centre[i] = std::acos(static_cast<float>(i) / static_cast<float>(kAcosTableSteps));
    for (int i = kAcosTableSteps; i < kAcosTableSpan; ++i) centre[i] = 0;
    // Keep the orientation strictly below pi so that it never lands on the wrapped bin.
    for (int i = -kAcosTableSpan; i < kAcosTableSteps / 10; ++i)
      if (centre[i] > kPi - 1e-6f) centre[i] = kPi - 1e-6f;
  }
};

}  // namespace

const float* grad_acos_table() {
  static const AcosTable table;  // built once, no heap
  return table.value + kAcosTableSpan;
}

namespace scalar {
namespace {

constexpr int kChunk = 256;  // pixels per pass over the stack buffers

// Where a row's orientation goes: the angle (ori), its acos table index (index), or nowhere.
struct OriOut {
  float* ori = nullptr;
  std::int32_t* index = nullptr;
  OriOut at(std::ptrdiff_t x) const {
    return {ori != nullptr ? ori + x : nullptr, index != nullptr ? index + x : nullptr};
  }
  bool wanted() const { return ori != nullptr || index != nullptr; }
};

// The table index of a scaled cosine c: (int) c, as the x86 vector conversion defines it for
// every input (NaN and values beyond the int range give INT_MIN, where C++ leaves the
// conversion undefined), clamped into the table. Finite image data never needs the clamp
// (|c| <= kAcosTableSteps + 1); NaN or infinite input pixels get index -kAcosTableSpan.
inline int acos_table_index(float c) {
  const bool in_int_range = c > -2147483904.0f && c < 2147483648.0f;  // false for NaN
  const int index = in_int_range ? static_cast<int>(c) : std::numeric_limits<int>::min();
  return index < -kAcosTableSpan ? -kAcosTableSpan : index > kAcosTableSpan - 1 ? kAcosTableSpan - 1 : index;
}

// The orientation of a pixel from its scaled cosine c (sign of gy still to be applied).
inline void store_orientation(float c, float gy, const float* acos_table, OriOut out) {
  // cos of the angle, negated when gy < 0 (sign-bit xor, as the reference: no branch).
  const int index = acos_table_index(detail::float_of(detail::bits_of(c) ^ (detail::bits_of(gy) & detail::kSignBit)));
  if (out.ori != nullptr) *out.ori = acos_table[index];
  if (out.index != nullptr) *out.index = index;
}

// Magnitude and orientation of one pixel from its winning (gx, gy, gx^2 + gy^2).
template <bool kPortable>
inline void finish_pixel(float gx, float gy, float m2, const float* acos_table, float* mag, OriOut out) {
  if (kPortable) {
    const float root = std::sqrt(m2);
    const float m = root > kMinMagnitude ? root : kMinMagnitude;  // also for a NaN root
    *mag = m;
    if (out.wanted()) store_orientation(gx * static_cast<float>(kAcosTableSteps) / m, gy, acos_table, out);
    return;
  }
  float inv = detail::reference_rsqrt_inline(m2);
  inv = inv < kMaxInverseMagnitude ? inv : kMaxInverseMagnitude;  // inf (flat pixel) -> clamp
  *mag = detail::reference_rcp_inline(inv);
  if (out.wanted()) store_orientation(gx * inv * static_cast<float>(kAcosTableSteps), gy, acos_table, out);
}

// Pixels with a border neighbour (x == 0 or x == width - 1), one at a time.
template <bool kPortable>
void border_pixel(const float* const* planes, int plane_count, std::ptrdiff_t row, std::ptrdiff_t up,
                  std::ptrdiff_t down, float gy_scale, int width, int x, const float* acos_table, float* mag,
                  OriOut out) {
  const int left = x > 0 ? -1 : 0;
  const int right = x < width - 1 ? 1 : 0;
  const float gx_scale = width == 1 ? 0.0f : (x > 0 && x < width - 1) ? 0.5f : 1.0f;
  float best_gx = 0, best_gy = 0, best_m2 = 0;
  for (int c = 0; c < plane_count; ++c) {
    const float* p = planes[c] + row + x;
    const float gx = (p[right] - p[left]) * gx_scale;
    const float gy = (p[down] - p[up]) * gy_scale;
    const float m2 = gx * gx + gy * gy;
    if (c == 0 || m2 > best_m2) {
      best_m2 = m2;
      best_gx = gx;
      best_gy = gy;
    }
  }
  finish_pixel<kPortable>(best_gx, best_gy, best_m2, acos_table, mag + x, out.at(x));
}

}  // namespace

namespace {

// kAcosIndex: the caller wants acos indices (out.index), else angles (out.ori, may be null). As a
// constant, the other pointer's tests fold away in the per-pixel loop.
template <bool kPortable, bool kAcosIndex>
void span(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows, bool row_above,
          bool row_below, int y, int x_begin, int x_end, float* mag_row, OriOut out) {
  if constexpr (kAcosIndex) out.ori = nullptr;
  else out.index = nullptr;
  // Row offsets and scale of the vertical difference for this row.
  const grad_mag_rows::RowRule rule = grad_mag_rows::row_rule(y, rows, row_above, row_below, src_stride);
  const std::ptrdiff_t up = rule.up, down = rule.down;
  const float gy_scale = rule.gy_scale;
  const float* acos_table = grad_acos_table();
  const std::ptrdiff_t row = rule.offset;
  const int inner_begin = x_begin > 1 ? x_begin : 1;
  const int inner_end = x_end < width - 1 ? x_end : width - 1;
  for (int x = x_begin; x < x_end && x < inner_begin; ++x)
    border_pixel<kPortable>(planes, plane_count, row, up, down, gy_scale, width, x, acos_table, mag_row, out);
  // Interior: central differences; the winning plane is chosen over stack buffers in
  // branch-free passes, then each pixel is finished with the table lookups.
  float best_gx[kChunk], best_gy[kChunk], best_m2[kChunk];
  for (int x0 = inner_begin; x0 < inner_end; x0 += kChunk) {
    const int n = inner_end - x0 < kChunk ? inner_end - x0 : kChunk;
    for (int c = 0; c < plane_count; ++c) {
      const float* mid = planes[c] + row + x0;
      const float* above = mid + up;
      const float* below = mid + down;
      if (c == 0) {
        for (int i = 0; i < n; ++i) {
          const float gx = (mid[i + 1] - mid[i - 1]) * 0.5f;
          const float gy = (below[i] - above[i]) * gy_scale;
          best_gx[i] = gx;
          best_gy[i] = gy;
          best_m2[i] = gx * gx + gy * gy;
        }
        continue;
      }
      for (int i = 0; i < n; ++i) {  // later planes replace only when strictly stronger
        const float gx = (mid[i + 1] - mid[i - 1]) * 0.5f;
        const float gy = (below[i] - above[i]) * gy_scale;
        const float m2 = gx * gx + gy * gy;
        const bool take = m2 > best_m2[i];
        best_gx[i] = take ? gx : best_gx[i];
        best_gy[i] = take ? gy : best_gy[i];
        best_m2[i] = take ? m2 : best_m2[i];
      }
    }
    float* mag = mag_row + x0;
    if (!out.wanted()) {
      for (int i = 0; i < n; ++i)
        finish_pixel<kPortable>(best_gx[i], best_gy[i], best_m2[i], acos_table, mag + i, OriOut{});
    } else {
      for (int i = 0; i < n; ++i)
        finish_pixel<kPortable>(best_gx[i], best_gy[i], best_m2[i], acos_table, mag + i, out.at(x0 + i));
    }
  }
  const int right_begin = inner_end > inner_begin ? inner_end : inner_begin;
  for (int x = right_begin > x_begin ? right_begin : x_begin; x < x_end; ++x)
    border_pixel<kPortable>(planes, plane_count, row, up, down, gy_scale, width, x, acos_table, mag_row, out);
}

// Rows [0, rows) of a band: every row a span over the whole width.
template <bool kPortable, bool kAcosIndex>
void band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows, bool row_above,
          bool row_below, float* mag, OriOut out, std::ptrdiff_t dst_stride) {
  for (int y = 0; y < rows; ++y) {
    const std::ptrdiff_t o = y * dst_stride;
    span<kPortable, kAcosIndex>(planes, plane_count, src_stride, width, rows, row_above, row_below, y, 0, width,
                                mag + o, out.at(o));
  }
}

}  // namespace

// The entry points, each in reference (kPortable false) and portable arithmetic.
void grad_mag_span(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, int y, int x_begin, int x_end, float* mag_row, float* ori_row) {
  span<false, false>(planes, plane_count, src_stride, width, rows, row_above, row_below, y, x_begin, x_end, mag_row,
                     OriOut{ori_row, nullptr});
}
void portable::grad_mag_span(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                             int rows, bool row_above, bool row_below, int y, int x_begin, int x_end, float* mag_row,
                             float* ori_row) {
  span<true, false>(planes, plane_count, src_stride, width, rows, row_above, row_below, y, x_begin, x_end, mag_row,
                    OriOut{ori_row, nullptr});
}

void grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                   bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride) {
  band<false, false>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, OriOut{ori, nullptr},
                     dst_stride);
}
void portable::grad_mag_band(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                             int rows, bool row_above, bool row_below, float* mag, float* ori,
                             std::ptrdiff_t dst_stride) {
  band<true, false>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, OriOut{ori, nullptr},
                    dst_stride);
}

void grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                              int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                              std::ptrdiff_t dst_stride) {
  band<false, true>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag,
                    OriOut{nullptr, acos_index}, dst_stride);
}
void portable::grad_mag_band_acos_index(const float* const* planes, int plane_count, std::ptrdiff_t src_stride,
                                        int width, int rows, bool row_above, bool row_below, float* mag,
                                        std::int32_t* acos_index, std::ptrdiff_t dst_stride) {
  band<true, true>(planes, plane_count, src_stride, width, rows, row_above, row_below, mag, OriOut{nullptr, acos_index},
                   dst_stride);
}

// A whole plane: a band without neighbour rows.
void grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height, float* mag,
              float* ori, std::ptrdiff_t dst_stride) {
  band<false, false>(planes, plane_count, src_stride, width, height, false, false, mag, OriOut{ori, nullptr},
                     dst_stride);
}
void portable::grad_mag(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
                        float* mag, float* ori, std::ptrdiff_t dst_stride) {
  band<true, false>(planes, plane_count, src_stride, width, height, false, false, mag, OriOut{ori, nullptr},
                    dst_stride);
}

void grad_mag_angles_from_indices(float* ori_row, int x_begin, int x_end) {
  const float* acos_table = grad_acos_table();
  int x = x_begin;
  for (; x + 4 <= x_end; x += 4) {  // 4 independent lookups per step (loop overhead)
    std::int32_t index[4];
    std::memcpy(index, ori_row + x, sizeof index);
    const float a0 = acos_table[index[0]], a1 = acos_table[index[1]], a2 = acos_table[index[2]],
                a3 = acos_table[index[3]];
    ori_row[x] = a0;
    ori_row[x + 1] = a1;
    ori_row[x + 2] = a2;
    ori_row[x + 3] = a3;
  }
  for (; x < x_end; ++x) {
    std::int32_t index;
    std::memcpy(&index, ori_row + x, sizeof index);
    ori_row[x] = acos_table[index];
  }
}

}  // namespace scalar
}  // namespace ubd
