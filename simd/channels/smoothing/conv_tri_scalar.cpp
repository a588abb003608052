// Triangle filter (the toolbox's convTri): a separable [1 2 .. r+1 .. 2 1] kernel with
// symmetric borders (x[-1] = x[0], x[-2] = x[1], ..., reflected again for lines shorter
// than the kernel), first along rows into `scratch`, then along columns into dst (so dst
// may be src: every source row is read before the first output row is written).
//
// Radius 1 keeps the reference's operation order, so that it matches convTri1 to the last
// bit: row pass t = (1/16) * ((x[i-1] + 2 x[i]) + x[i+1]), column pass
// out = (t[j-1] + 2 t[j]) + t[j+1].
//
// Radius r >= 2 uses the identity triangle(r) = box(r+1) * box(r+1) and sums each box as a
// balanced sequence of pairs, so that every output is the same short expression of its
// inputs (no running sum, nothing drifts along a line, any vector width can reproduce it).
// With n = r + 1 and, along one line x[0 .. len):
//   e[k]   = x[reflect(k - r)]                                  k in [0, len + 2r)
//   box[k] = pairs(e, k)                                        k in [0, len + r)
//   out[i] = pairs(box, i)                                      i in [0, len)
//   pairs(a, k) = (...((a[k] + a[k+1]) + (a[k+2] + a[k+3])) + ... ) [+ a[k+n-1] if n is odd]
// (left to right: the first pair, then each further pair added as a sum, then the odd
// last term). out[i] = sum_{|d| <= r} (n - |d|) x[reflect(i + d)]. The row pass stores
// these sums unscaled; the column pass applies them to the columns of that and multiplies
// once by 1 / n^4 (a float constant). The vector kernels compute the same expressions,
// sharing the pair sums between neighbouring outputs (simd/channels/smoothing/conv_tri_vector.h).
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <utility>

#include "simd/channels/table/channel_scalar.h"

namespace ubd::scalar {
namespace {

// Index of sample i of a length-n signal mirrored about both ends (repeatedly, so that any
// radius works on any size).
inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

// ---- radius 1 ----

void rows_radius1(const float* src, std::ptrdiff_t src_stride, float* t, int width, int height) {
  constexpr float kCentre = 2, kNorm = 1.0f / 16;  // [1 2 1] twice, normalised once here
  for (int y = 0; y < height; ++y) {
    const float* s = src + y * src_stride;
    float* o = t + static_cast<std::ptrdiff_t>(y) * width;
    if (width == 1) {
      o[0] = kNorm * (s[0] + kCentre * s[0] + s[0]);
      continue;
    }
    o[0] = kNorm * (s[0] + kCentre * s[0] + s[1]);
    for (int x = 1; x < width - 1; ++x) o[x] = kNorm * (s[x - 1] + kCentre * s[x] + s[x + 1]);
    o[width - 1] = kNorm * (s[width - 2] + kCentre * s[width - 1] + s[width - 1]);
  }
}

void columns_radius1(const float* t, float* dst, std::ptrdiff_t dst_stride, int width, int height) {
  constexpr float kCentre = 2;
  for (int y = 0; y < height; ++y) {
    const float* up = t + static_cast<std::ptrdiff_t>(y > 0 ? y - 1 : 0) * width;
    const float* mid = t + static_cast<std::ptrdiff_t>(y) * width;
    const float* down = t + static_cast<std::ptrdiff_t>(y < height - 1 ? y + 1 : height - 1) * width;
    float* o = dst + y * dst_stride;
    for (int x = 0; x < width; ++x) o[x] = up[x] + kCentre * mid[x] + down[x];
  }
}

// ---- radius >= 2: box of boxes, pair sums ----

// `lines` (<= kLines) parallel lines (line c at in + c * in_line, its sample i at
// + i * in_along; the same for out): out[i] = pairs(box, i) (times scale when scaled) for
// i in [0, len), box as above. The lines advance together, one sample at a time, so that a
// block of adjacent columns walks down the rows once, and the loops over the lines are
// simple enough for the compiler to vectorise.
//
// A pairs() sum is P[k] + P[k+2] + ... (+ a[k+n-1] for odd n) with P[k] = a[k] + a[k+1]:
// each pair of samples (P[k] = e[k] + e[k+1]) and of boxes (Q[k] = box[k] + box[k+1]) is
// added once and kept in a ring of the last r (stored twice, at k % r and k % r + r, so
// that the r kept are contiguous). Sample t of e completes P[t-1], box[t-r], Q[t-r-1] and
// out[t-2r]. Radii beyond the rings recompute every box, which gives the same values.
// 32 lines (more is slower, fewer much slower: the row pass walks 32 rows at once) and rings
// for r <= 16: 8 KB of stack.
constexpr int kMaxRing = 16;
constexpr int kLines = 32;

// kFixedLines > 0: `lines` is that (a constant trip count for the loops over the lines).
template <int kFixedLines>
void triangle_lines_n(const float* in, std::ptrdiff_t in_line, std::ptrdiff_t in_along, float* out,
                      std::ptrdiff_t out_line, std::ptrdiff_t out_along, int any_lines, int len, int r, bool scaled,
                      float scale) {
  const int lines = kFixedLines > 0 ? kFixedLines : any_lines;
  const int n = r + 1, half = n / 2;
  const bool odd = n % 2 != 0;
  auto load_e = [&](int k, float* v) {  // e[k] of every line, e[k] = x[reflect(k - r)]
    const int i = k - r;
    const float* x = in + (i >= 0 && i < len ? i : reflect(i, len)) * in_along;
    for (int c = 0; c < lines; ++c) v[c] = x[c * in_line];
  };
  auto store = [&](int i, const float* v) {
    for (int c = 0; c < lines; ++c) out[c * out_line + i * out_along] = scaled ? v[c] * scale : v[c];
  };
  if (r > kMaxRing) {  // every box recomputed: pairs(e, k), then pairs(box, i)
    auto box = [&](int k, float* b) {
      float e0[kLines], e1[kLines];
      load_e(k, e0);
      load_e(k + 1, e1);
      for (int c = 0; c < lines; ++c) b[c] = e0[c] + e1[c];
      for (int m = 2; m + 1 < n; m += 2) {
        load_e(k + m, e0);
        load_e(k + m + 1, e1);
        for (int c = 0; c < lines; ++c) b[c] = b[c] + (e0[c] + e1[c]);
      }
      if (odd) {
        load_e(k + n - 1, e0);
        for (int c = 0; c < lines; ++c) b[c] = b[c] + e0[c];
      }
    };
    for (int i = 0; i < len; ++i) {
      float v[kLines], b0[kLines], b1[kLines];
      box(i, b0);
      box(i + 1, b1);
      for (int c = 0; c < lines; ++c) v[c] = b0[c] + b1[c];
      for (int m = 2; m + 1 < n; m += 2) {
        box(i + m, b0);
        box(i + m + 1, b1);
        for (int c = 0; c < lines; ++c) v[c] = v[c] + (b0[c] + b1[c]);
      }
      if (odd) {
        box(i + n - 1, b0);
        for (int c = 0; c < lines; ++c) v[c] = v[c] + b0[c];
      }
      store(i, v);
    }
    return;
  }
  float p_ring[2 * kMaxRing][kLines], q_ring[2 * kMaxRing][kLines];
  float e_rows[2][kLines], box_rows[2][kLines], v[kLines];
  float *e_prev = e_rows[0], *e_cur = e_rows[1], *box_prev = box_rows[0], *box_cur = box_rows[1];
  auto keep = [&](float(*ring)[kLines], int slot, const float* a, const float* b) {  // a + b at slot, slot + r
    for (int c = 0; c < lines; ++c) ring[slot][c] = ring[slot + r][c] = a[c] + b[c];
  };
  // sums[c] = ring[first] + ring[first + 2] + ... (half terms), + last[c] for odd n.
  auto pair_sums = [&](float(*ring)[kLines], int first, const float* last, float* sums) {
    for (int c = 0; c < lines; ++c) sums[c] = ring[first][c];
    for (int m = 1; m < half; ++m)
      for (int c = 0; c < lines; ++c) sums[c] = sums[c] + ring[first + 2 * m][c];
    if (odd)
      for (int c = 0; c < lines; ++c) sums[c] = sums[c] + last[c];
  };
  load_e(0, e_prev);
  for (int t = 1, p_slot = 0, q_slot = 0; t < len + 2 * r; ++t) {  // p_slot = (t-1) % r
    load_e(t, e_cur);
    keep(p_ring, p_slot, e_prev, e_cur);  // P[t-1]
    p_slot = p_slot + 1 < r ? p_slot + 1 : 0;
    const int k = t - r;
    if (k >= 0) {
      pair_sums(p_ring, p_slot, e_cur, box_cur);  // box[k]: P[k] is at (t-1-(r-1)) % r = p_slot now
      if (k >= 1) {
        keep(q_ring, q_slot, box_prev, box_cur);  // Q[k-1], q_slot = (k-1) % r
        q_slot = q_slot + 1 < r ? q_slot + 1 : 0;
        if (k - r >= 0) {
          pair_sums(q_ring, q_slot, box_cur, v);  // out[k-r]: Q[k-r] is at q_slot now
          store(k - r, v);
        }
      }
      std::swap(box_prev, box_cur);
    }
    std::swap(e_prev, e_cur);
  }
}

void triangle_lines(const float* in, std::ptrdiff_t in_line, std::ptrdiff_t in_along, float* out,
                    std::ptrdiff_t out_line, std::ptrdiff_t out_along, int lines, int len, int r, bool scaled,
                    float scale) {
  if (lines == kLines)
    triangle_lines_n<kLines>(in, in_line, in_along, out, out_line, out_along, lines, len, r, scaled, scale);
  else triangle_lines_n<0>(in, in_line, in_along, out, out_line, out_along, lines, len, r, scaled, scale);
}

void triangle_general(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                      int height, int r, float* scratch) {
  const int n = r + 1;
  const float norm = 1.0f / static_cast<float>(n * n * n * n);
  const std::ptrdiff_t w = width;
  for (int y = 0; y < height; y += kLines) {  // blocks of rows, then blocks of columns
    const int lines = height - y < kLines ? height - y : kLines;
    triangle_lines(src + y * src_stride, src_stride, 1, scratch + y * w, w, 1, lines, width, r, false, 1.0f);
  }
  for (int x = 0; x < width; x += kLines) {
    const int lines = width - x < kLines ? width - x : kLines;
    triangle_lines(scratch + x, 1, w, dst + x, 1, dst_stride, lines, height, r, true, norm);
  }
}

}  // namespace

void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width, int height,
              int radius, float* scratch) {
  // An empty plane is nothing to filter (the passes below assume at least one sample per line).
  if (width <= 0 || height <= 0) return;
  if (radius <= 0) {  // identity (copy when not in place)
    if (src == dst && src_stride == dst_stride) return;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) dst[y * dst_stride + x] = src[y * src_stride + x];
    return;
  }
  if (radius == 1) {
    rows_radius1(src, src_stride, scratch, width, height);
    columns_radius1(scratch, dst, dst_stride, width, height);
    return;
  }
  triangle_general(src, src_stride, dst, dst_stride, width, height, radius, scratch);
}

}  // namespace ubd::scalar
