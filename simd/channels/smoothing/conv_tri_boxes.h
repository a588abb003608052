// Radius >= 2 of the vector triangle filter (simd/channels/smoothing/conv_tri_vector.h): the shared pair sums
// along the rows (whole-row passes, or in registers) and down the columns (rings of rows).
#pragma once

#include <cstddef>
#include <cstring>

#include "simd/channels/smoothing/conv_tri_lanes.h"

namespace ubd::conv_tri_vector {
namespace {  // internal linkage, see conv_tri_lanes.h

template <class L>
struct Boxes {
  using V = typename L::V;

  // out[i] = (((t[0][i] + t[1][i]) + t[2][i]) + ...) [* scale], i in [0, len), N terms.
  template <int N, bool kScaled>
  static void sum_n(const float* const* terms, float* out, int len, float scale) {
    const float* t[N];  // local copies: kept in registers (stores to out cannot move them)
    for (int j = 0; j < N; ++j) t[j] = terms[j];
    const V vscale = L::splat(scale);
    if (cover<L>(0, len, [&](int i) {
          V acc = L::add(L::load(t[0] + i), L::load(t[1] + i));
          for (int j = 2; j < N; ++j) acc = L::add(acc, L::load(t[j] + i));
          L::store(out + i, kScaled ? L::mul(acc, vscale) : acc);
        }))
      return;
    for (int i = 0; i < len; ++i) {
      float acc = t[0][i] + t[1][i];
      for (int j = 2; j < N; ++j) acc = acc + t[j][i];
      out[i] = kScaled ? acc * scale : acc;
    }
  }
  template <bool kScaled>
  static void sum_any(const float* const* t, int count, float* out, int len, float scale) {
    const V vscale = L::splat(scale);
    if (cover<L>(0, len, [&](int i) {
          V acc = L::add(L::load(t[0] + i), L::load(t[1] + i));
          for (int j = 2; j < count; ++j) acc = L::add(acc, L::load(t[j] + i));
          L::store(out + i, kScaled ? L::mul(acc, vscale) : acc);
        }))
      return;
    for (int i = 0; i < len; ++i) {
      float acc = t[0][i] + t[1][i];
      for (int j = 2; j < count; ++j) acc = acc + t[j][i];
      out[i] = kScaled ? acc * scale : acc;
    }
  }
  template <bool kScaled = false>
  static void sum(const float* const* t, int count, float* out, int len, float scale = 1.0f) {
    switch (count) {
      case 2: sum_n<2, kScaled>(t, out, len, scale); return;
      case 3: sum_n<3, kScaled>(t, out, len, scale); return;
      case 4: sum_n<4, kScaled>(t, out, len, scale); return;
      default: sum_any<kScaled>(t, count, out, len, scale); return;
    }
  }

  // The terms of a pairs() sum over pair sums p (and, for odd n, the last single term).
  static int pair_terms(const float** terms, const float* p, std::ptrdiff_t pair_step, const float* odd_last, int n) {
    int count = 0;
    for (int m = 0; m + 1 < n; m += 2) terms[count++] = p + (m / 2) * pair_step;
    if (n % 2 != 0) terms[count++] = odd_last;
    return count;
  }
};

// Buffers and rings of the radius >= 2 schedule, carved from scratch: every buffer starts on
// a 64-byte boundary (so that the whole-row stores are aligned).
struct TreeLayout {
  static constexpr int kAlignFloats = ScratchAlign::kFloats;
  int ring_x = 0;                  // row-filtered rows kept
  std::ptrdiff_t row_buf = 0;      // floats of each row-pass buffer (t1, t2)
  std::ptrdiff_t ring_stride = 0;  // floats of each ring row
  std::size_t floats = 0;          // scratch needed, alignment slack included
  static std::ptrdiff_t round_up(std::ptrdiff_t v) { return ScratchAlign::round_up(v); }
  static TreeLayout of(int width, int height, int r) {
    TreeLayout t;
    t.ring_x = height < r ? height : r;
    // + 5 vectors of 16: the register row pass reads 4 vectors beyond the row's last one.
    t.row_buf = round_up(static_cast<std::ptrdiff_t>(width) + 2 * r) + 5 * kAlignFloats;
    t.ring_stride = round_up(width);
    t.floats = static_cast<std::size_t>(kAlignFloats - 1 + 2 * t.row_buf + (t.ring_x + 2 * r + 2) * t.ring_stride);
    return t;
  }
  static float* aligned(float* p) { return ScratchAlign::aligned(p); }
};

// The row pass of radius R in registers, for radii whose shifts fit in two vectors: the
// four sums of Tree::filter_row on whole vectors of e (the row with R reflected samples each
// side, copied to an aligned buffer), the neighbours of a vector taken by lane shifts of it
// and the next one instead of unaligned loads. Vector b of each sum needs vector b + 1 of
// the one before, so the four run as a pipeline, each a vector behind the previous one.
template <class L, int R>
struct RowInRegisters {
  using V = typename L::V;
  static constexpr int N = L::kLanes, n = R + 1, half = n / 2;
  static constexpr bool kOdd = n % 2 != 0;
  static constexpr bool kSupported = 2 * (half - 1) <= N && (!kOdd || R <= N);

  template <int K>
  static V sh(V a, V b) {  // lanes K .. K + N - 1 of a:b
    if constexpr (K == 0) return a;
    else if constexpr (K == N) return b;
    else return L::template shift<K>(a, b);
  }
  // acc + sh<2M>(a, b) + sh<2M + 2>(a, b) + ... over the pair terms M .. half - 1.
  template <int M>
  static V add_pairs(V acc, V a, V b) {
    if constexpr (M >= half) return acc;
    else return add_pairs<M + 1>(L::add(acc, sh<2 * M>(a, b)), a, b);
  }
  static V pair(V a, V b) { return L::add(a, sh<1>(a, b)); }  // P or Q
  // box (or X) from pair vectors p0, p1 and, for odd n, the singles e0, e1 (box for X).
  static V sum(V p0, V p1, V e0, V e1) {
    const V acc = add_pairs<1>(p0, p0, p1);
    if constexpr (kOdd) return L::add(acc, sh<R>(e0, e1));
    else return acc;
  }

  // e: row_buf floats (aligned); x_out: room for whole vectors up to round_up(width, N).
  static void filter_row(const float* s, int width, float* e, float* x_out) {
    const int blocks = (width + N - 1) / N;
    for (int k = 0; k < R; ++k) e[k] = s[reflect(k - R, width)];
    std::memcpy(e + R, s, static_cast<std::size_t>(width) * sizeof(float));
    for (int k = width + R; k < width + 2 * R; ++k) e[k] = s[reflect(k - R, width)];
    for (int k = width + 2 * R; k < (blocks + 4) * N; ++k) e[k] = 0;  // lanes past the row
    auto E = [&](int b) { return L::load(e + b * N); };
    V e2 = E(2), e3 = E(3);
    const V e0 = E(0), e1 = E(1);
    const V p0 = pair(e0, e1), p1 = pair(e1, e2);
    V p2 = pair(e2, e3);
    V box0 = sum(p0, p1, e0, e1), box1 = sum(p1, p2, e1, e2);
    V q0 = pair(box0, box1);
    for (int b = 0; b < blocks; ++b) {  // in: E(b+2), E(b+3), P(b+2), box(b), box(b+1), Q(b)
      const V e4 = E(b + 4);
      const V p3 = pair(e3, e4);
      const V box2 = sum(p2, p3, e2, e3);
      const V q1 = pair(box1, box2);
      L::store(x_out + b * N, sum(q0, q1, box0, box1));
      e2 = e3;
      e3 = e4;
      p2 = p3;
      box0 = box1;
      box1 = box2;
      q0 = q1;
    }
  }
};

template <class L>
struct Tree {
  using B = Boxes<L>;
  using V = typename L::V;
  static constexpr int kMaxTerms = 64;  // terms of one sum: r / 2 + 1 (radius <= 126)

  // X = the row pass of the specification for row s (unscaled); t1, t2 hold width + 2r
  // floats each. e[k] = s[reflect(k - r)] is not materialised: inside the row it is s.
  // (noinline, as fused_step: inlined into run() both compile to slower loops, -15%.)
  __attribute__((noinline)) static void filter_row(const float* s, int width, int r, float* t1, float* t2,
                                                   float* x_out) {
    const int n = r + 1;
    auto e = [&](int k) { return s[reflect(k - r, width)]; };
    // P[k] = e[k] + e[k+1], k in [0, width + 2r - 1): reflected taps at both ends.
    const int p_len = width + 2 * r - 1;
    for (int k = 0; k < r; ++k) t1[k] = e(k) + e(k + 1);
    const float* terms[kMaxTerms];
    terms[0] = s;
    terms[1] = s + 1;
    B::sum(terms, 2, t1 + r, width - 1);
    for (int k = width - 1 + r; k < p_len; ++k) t1[k] = e(k) + e(k + 1);
    // box[k] = P[k] + P[k+2] + ... (+ e[k + r] = s[reflect(k)] for odd n), k in [0, width + r).
    int count = B::pair_terms(terms, t1, 2, s, n);
    if (n % 2 == 0) {
      B::sum(terms, count, t2, width + r);
    } else {
      B::sum(terms, count, t2, width);
      for (int k = width; k < width + r; ++k) {
        float acc = t1[k];
        for (int m = 2; m + 1 < n; m += 2) acc = acc + t1[k + m];
        t2[k] = acc + e(k + r);
      }
    }
    // Q[k] = box[k] + box[k+1] (over P, no longer needed); X = Q[i] + Q[i+2] + ... (+ box[i+r]).
    terms[0] = t2;
    terms[1] = t2 + 1;
    B::sum(terms, 2, t1, width + r - 1);
    count = B::pair_terms(terms, t1, 2, t2 + r, n);
    B::sum(terms, count, x_out, width);
  }

  using RowPass = void (*)(const float* s, int width, int r, float* t1, float* t2, float* x_out);
  template <int R>
  static void row_in_registers(const float* s, int width, int, float* t1, float*, float* x_out) {
    RowInRegisters<L, R>::filter_row(s, width, t1, x_out);
  }
  template <int R>
  static RowPass row_pass_if_supported() {
    if constexpr (L::kCheapShifts && RowInRegisters<L, R>::kSupported) return &row_in_registers<R>;
    else return &filter_row;
  }
  static RowPass row_pass_for(int r) {
    switch (r) {
      case 2: return row_pass_if_supported<2>();
      case 3: return row_pass_if_supported<3>();
      case 4: return row_pass_if_supported<4>();
      case 5: return row_pass_if_supported<5>();
      case 6: return row_pass_if_supported<6>();
      case 7: return row_pass_if_supported<7>();
      case 8: return row_pass_if_supported<8>();
      default: return &filter_row;
    }
  }

  // One steady-state step of the column pass, fused over each vector of columns:
  //   p_new = x_prev + x_cur                               (stored: P[k-1])
  //   box   = p[0] + p[1] + ... (+ x_cur for odd n)        (stored: box[j]; p[] = P[j], P[j+2], ..)
  //   q_new = box_prev + box                               (stored: Q[j-1])
  //   out   = (q[0] + q[1] + ... (+ box for odd n)) * norm (q[] = Q[y], Q[y+2], ..)
  // For even n the last p is p_new and the last q is q_new (taken from registers).
  struct Step {
    const float* x_prev;
    const float* x_cur;
    float* p_new;
    const float* p[kMaxTerms];  // the earlier P rows of box (without p_new)
    int p_count;
    float* box;
    const float* box_prev;
    float* q_new;
    const float* q[kMaxTerms];  // the earlier Q rows of out (without q_new)
    int q_count;
    float* out;
  };
  // N = terms in p[] and in q[] (the same for both); kN > 0 fixes it at compile time.
  template <bool kOdd, int kN>
  __attribute__((noinline)) static void fused_step(const Step& st, int width, float norm) {
    const int count = kN > 0 ? kN : st.p_count;
    const float* p[kMaxTerms];
    const float* q[kMaxTerms];
    for (int m = 0; m < count; ++m) {
      p[m] = st.p[m];
      q[m] = st.q[m];
    }
    const float *x_prev = st.x_prev, *x_cur = st.x_cur, *box_prev = st.box_prev;
    float *p_out = st.p_new, *box_out = st.box, *q_out = st.q_new, *o = st.out;
    const V vnorm = L::splat(norm);
    if (cover<L>(0, width, [&](int x) {
          const V cur = L::load(x_cur + x);
          const V p_new = L::add(L::load(x_prev + x), cur);
          L::store(p_out + x, p_new);
          V box = L::load(p[0] + x);
          for (int m = 1; m < count; ++m) box = L::add(box, L::load(p[m] + x));
          box = L::add(box, kOdd ? cur : p_new);
          L::store(box_out + x, box);
          const V q_new = L::add(L::load(box_prev + x), box);
          L::store(q_out + x, q_new);
          V out = L::load(q[0] + x);
          for (int m = 1; m < count; ++m) out = L::add(out, L::load(q[m] + x));
          out = L::add(out, kOdd ? box : q_new);
          L::store(o + x, L::mul(out, vnorm));
        }))
      return;
    for (int x = 0; x < width; ++x) {
      const float cur = x_cur[x];
      const float p_new = x_prev[x] + cur;
      p_out[x] = p_new;
      float box = p[0][x];
      for (int m = 1; m < count; ++m) box = box + p[m][x];
      box = box + (kOdd ? cur : p_new);
      box_out[x] = box;
      const float q_new = box_prev[x] + box;
      q_out[x] = q_new;
      float out = q[0][x];
      for (int m = 1; m < count; ++m) out = out + q[m][x];
      out = out + (kOdd ? box : q_new);
      o[x] = out * norm;
    }
  }
  template <bool kOdd>
  static void fused_step_any(const Step& st, int width, float norm) {
    switch (st.p_count) {
      case 1: fused_step<kOdd, 1>(st, width, norm); return;
      case 2: fused_step<kOdd, 2>(st, width, norm); return;
      case 3: fused_step<kOdd, 3>(st, width, norm); return;
      default: fused_step<kOdd, 0>(st, width, norm); return;
    }
  }

  static void run(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                  int height, int r, float* scratch, const TreeLayout& layout) {
    const int n = r + 1;
    const bool odd = n % 2 != 0;
    const float norm = 1.0f / static_cast<float>(n * n * n * n);
    const std::ptrdiff_t w = layout.ring_stride;
    float* t1 = TreeLayout::aligned(scratch);
    float* t2 = t1 + layout.row_buf;
    float* ring_x = t2 + layout.row_buf;                            // layout.ring_x rows: row j in slot j % ring_x
    float* ring_p = ring_x + layout.ring_x * w;                     // r rows: P[k] in slot k % r
    float* ring_box = ring_p + static_cast<std::ptrdiff_t>(r) * w;  // 2 rows: box[k] in slot k % 2
    float* ring_q = ring_box + 2 * w;                               // r rows: Q[k] in slot k % r
    const RowPass row_pass = row_pass_for(r);
    int filtered = 0;          // rows [0, filtered) are row-filtered
    auto x_row = [&](int j) {  // plane row j, row-filtered
      for (; filtered <= j; ++filtered)
        row_pass(src + filtered * src_stride, width, r, t1, t2, ring_x + (filtered % layout.ring_x) * w);
      return ring_x + (j % layout.ring_x) * w;
    };
    auto p_row = [&](int k) { return ring_p + (k % r) * w; };
    auto box_row = [&](int k) { return ring_box + (k % 2) * w; };
    auto q_row = [&](int k) { return ring_q + (k % r) * w; };
    const float* terms[kMaxTerms];
    // Step k brings in e[k] = X[reflect(k - r)] and completes P[k-1], box[j = k-r], Q[j-1]
    // and output row y = j - r (each when it exists).
    for (int k = 0; k < height + 2 * r; ++k) {
      const float* cur = x_row(reflect(k - r, height));
      if (k < 1) continue;
      const float* prev = x_row(reflect(k - 1 - r, height));
      const int j = k - r, y = j - r;
      if (y >= 0) {
        Step st;
        st.x_prev = prev;
        st.x_cur = cur;
        st.p_new = p_row(k - 1);
        st.p_count = 0;
        for (int m = 0; m + 1 < n; m += 2)
          if (odd || j + m != k - 1) st.p[st.p_count++] = p_row(j + m);
        st.box = box_row(j);
        st.box_prev = box_row(j - 1);
        st.q_new = q_row(j - 1);
        st.q_count = 0;
        for (int m = 0; m + 1 < n; m += 2)
          if (odd || y + m != j - 1) st.q[st.q_count++] = q_row(y + m);
        st.out = dst + y * dst_stride;
        if (odd) fused_step_any<true>(st, width, norm);
        else fused_step_any<false>(st, width, norm);
        continue;
      }
      // The first 2r steps: the same sums, one at a time, as far as they exist.
      terms[0] = prev;
      terms[1] = cur;
      B::sum(terms, 2, p_row(k - 1), width);
      if (j < 0) continue;
      int count = 0;
      for (int m = 0; m + 1 < n; m += 2) terms[count++] = p_row(j + m);
      if (odd) terms[count++] = cur;
      B::sum(terms, count, box_row(j), width);
      if (j < 1) continue;
      terms[0] = box_row(j - 1);
      terms[1] = box_row(j);
      B::sum(terms, 2, q_row(j - 1), width);
    }
  }
};

}  // namespace
}  // namespace ubd::conv_tri_vector
