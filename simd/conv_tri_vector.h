// The triangle filter for the vector ISAs: one schedule, instantiated by the SSE4.1, AVX2 and
// NEON conv_tri.cpp files with their lane type. Include it after the ISA's
// fp_contract_off.h (no FMA contraction), and only from those files.
//
// Bit-exact with simd/scalar/conv_tri.cpp (the specification): every output element gets
// the same operations on the same values in the same order; only the schedule differs.
// Row tails are handled by one last vector moved back over the end of the row (it
// recomputes some outputs with the same values), so no loop has a per-element border test.
//
// Radius 1: one pass over the plane. The row-filtered rows t live in three rows of scratch
// (t[j] in row j % 3); the loop that row-filters source row y + 1 also emits output row y
// from t[y-1], t[y] and the freshly filtered vector. Its three taps come from one load per
// vector and two lane shifts of it and the previous one (unaligned loads that straddle
// cache lines are what limited it). The first and last columns (reflected taps) are
// scalar, once per row.
//
// Radius r >= 2 (n = r + 1): the pair sums of the specification are shared between
// neighbouring outputs. Along a row, P[k] = e[k] + e[k+1] (e: the row with r reflected
// samples each side, never materialised), box[k] = P[k] + P[k+2] + ... (+ e[k+r] for odd
// n), Q[k] = box[k] + box[k+1] and X[i] = Q[i] + Q[i+2] + ... (+ box[i+r]) are whole-row
// passes over two short buffers, or, where a lane shift is one instruction (kCheapShifts)
// and the radius small enough, one pass in registers (RowInRegisters); down the columns the same four sums are taken over rows
// kept in rings (row-filtered rows X, P, box and Q rows), fused in one pass per output row,
// which is emitted as soon as its last input row is in. Plane row j is row-filtered once,
// when first needed; at the borders the reflected rows are served from the X ring (it keeps
// the last min(height, r) filtered rows: the rows a border reflects onto are among them).
// In place (dst == src) is safe: output row y is written after source rows up to y + r
// have been read, and no source row is read twice.
//
// Scratch: radius 1 takes min(height, 3) rows (rounded up to 16 floats and aligned when
// there is room); radius >= 2 takes 2 row buffers of width + 2r + 80 and
// min(height, r) + 2r + 2 ring rows, each rounded up to 16 floats and 64-byte aligned. When that exceeds conv_tri_scratch_floats() (planes lower than about
// 2r + 4 rows), or for an aliasing the schedule does not handle (dst == src with a
// different stride), the scalar kernel runs instead.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "simd/channel_kernels.h"
#include "simd/scalar/channel_scalar.h"

namespace ubd::conv_tri_vector {

// The lane policy L provides:
//   using V = <vector of floats>;  static constexpr int kLanes;
//   static V load(const float*);  static void store(float*, V);   (unaligned)
//   static V add(V, V);  static V mul(V, V);  static V splat(float);
//   static V add_twice(V a, V b);  // a + 2 * b, rounded as the two separate operations
//   template <int K> static V shift(V a, V b);  // lanes K .. K + kLanes - 1 of a:b, 0 < K < kLanes
//   static constexpr bool kCheapShifts;  // one instruction: the radius >= 2 row pass uses them

// Sample i of a length-n signal mirrored about both ends (as the scalar kernel).
static inline int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -1 - i : 2 * n - 1 - i;
  return i;
}

// Rows carved from scratch start on 64-byte boundaries where there is room (whole-row
// stores that straddle cache lines are slow).
struct ScratchAlign {
  static constexpr int kFloats = 16;
  static std::ptrdiff_t round_up(std::ptrdiff_t v) { return (v + kFloats - 1) / kFloats * kFloats; }
  static float* aligned(float* p) {
    const std::size_t misalign = reinterpret_cast<std::uintptr_t>(p) % (kFloats * sizeof(float));
    return misalign == 0 ? p : p + (kFloats * sizeof(float) - misalign) / sizeof(float);
  }
};

// Calls body(x) for vectors covering [begin, end): whole vectors, then one last vector
// moved back to end - kLanes (overlapping the previous one: it recomputes the same
// values, so callers only use it where no input of the range is written by the loop).
// Returns false, calling nothing, when the range is shorter than one vector.
template <class L, class Body>
bool cover(int begin, int end, Body body) {
  if (end - begin < L::kLanes) return false;
  int x = begin;
  for (; x + L::kLanes <= end; x += L::kLanes) body(x);
  if (x < end) body(end - L::kLanes);
  return true;
}

// ---- radius 1 ----

template <class L>
struct Radius1 {
  using V = typename L::V;
  static constexpr float kCentre = 2, kNorm = 1.0f / 16;

  // t[x] of row s (any x, reflected taps).
  static float row_at(const float* s, int x, int width) {
    const float left = s[x > 0 ? x - 1 : 0], right = s[x + 1 < width ? x + 1 : width - 1];
    return kNorm * (left + kCentre * s[x] + right);
  }
  static V row_vec(V left, V centre, V right, V norm) {
    return L::mul(norm, L::add(L::add_twice(left, centre), right));
  }

  // The vectors of a row, covering [1, width - 1): x = 1, 1 + N, ... while x + N <= width - 1,
  // then one tail vector at width - 1 - N (overlapping the previous one). Calls
  // body(x, ring_x, s[x-1 ..], s[x ..], s[x+1 ..]), where ring_x is the position of the
  // vector in the ring rows: x, and for the tail vector `tail`, an area of its own beyond
  // the row where there is room. (A vector load of a ring row must read what exactly one
  // recent store wrote: a load spanning two recent stores, as the overlapping tail makes
  // them, cannot be forwarded from the stores and waits for them.)
  // Unaligned loads that straddle cache lines are slow: while the next vector lies inside
  // the row, each step loads one vector and shifts the other two taps out of it and the
  // previous one; the last vectors load all three.
  template <class Body>
  static bool row_vectors(const float* s, int width, int tail, Body body) {
    constexpr int N = L::kLanes;
    const int end = width - 1;
    if (end - 1 < N) return false;
    int x = 1;
    V left = L::load(s);
    for (; x + 2 * N - 1 <= width; x += N) {
      const V next = L::load(s + x + N - 1);
      body(x, x, left, L::template shift<1>(left, next), L::template shift<2>(left, next));
      left = next;
    }
    for (; x + N <= end; x += N) body(x, x, L::load(s + x - 1), L::load(s + x), L::load(s + x + 1));
    if (x < end) body(end - N, tail, L::load(s + end - N - 1), L::load(s + end - N), L::load(s + end - N + 1));
    return true;
  }
  // The same vectors for the last output row (no source row).
  template <class Body>
  static bool grid(int width, int tail, Body body) {
    constexpr int N = L::kLanes;
    const int end = width - 1;
    if (end - 1 < N) return false;
    int x = 1;
    for (; x + N <= end; x += N) body(x, x);
    if (x < end) body(end - N, tail);
    return true;
  }

  static void filter_row(const float* s, float* t, int width, int tail) {
    const V norm = L::splat(kNorm);
    t[0] = row_at(s, 0, width);
    if (!row_vectors(s, width, tail, [&](int, int rx, V l, V c, V r) { L::store(t + rx, row_vec(l, c, r, norm)); }))
      for (int x = 1; x < width - 1; ++x) t[x] = row_at(s, x, width);
    if (width > 1) t[width - 1] = row_at(s, width - 1, width);
  }

  // o = column sum of up, mid, down (the last output row).
  static void column(const float* up, const float* mid, const float* down, float* o, int width, int tail) {
    auto one = [&](int x) { o[x] = up[x] + kCentre * mid[x] + down[x]; };
    one(0);
    if (!grid(width, tail, [&](int x, int rx) {
          L::store(o + x, L::add(L::add_twice(L::load(up + rx), L::load(mid + rx)), L::load(down + rx)));
        }))
      for (int x = 1; x < width - 1; ++x) one(x);
    if (width > 1) one(width - 1);
  }

  // next = t of source row s; o = column sum of prev, cur, next (three different rows).
  static void fused(const float* s, const float* prev, const float* cur, float* next, float* o, int width,
                    int tail) {
    const V norm = L::splat(kNorm);
    auto one = [&](int x) {
      const float t = row_at(s, x, width);
      next[x] = t;
      o[x] = prev[x] + kCentre * cur[x] + t;
    };
    one(0);
    if (!row_vectors(s, width, tail, [&](int x, int rx, V l, V c, V r) {
          const V t = row_vec(l, c, r, norm);
          L::store(next + rx, t);
          L::store(o + x, L::add(L::add_twice(L::load(prev + rx), L::load(cur + rx)), t));
        }))
      for (int x = 1; x < width - 1; ++x) one(x);
    if (width > 1) one(width - 1);
  }

  // t[j] in slot j % 3 of scratch (min(height, 3) rows). Where the scratch has room, each
  // slot is placed so that its vector stores (from column 1) are aligned, and has the tail
  // area after the row; else the slots are packed and the tail vector sits in place.
  static void run(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                  int height, float* scratch) {
    constexpr int kA = ScratchAlign::kFloats;
    const int rows = height < 3 ? height : 3;
    const std::ptrdiff_t padded = ScratchAlign::round_up(width) + 2 * kA;  // row, then the tail area
    const bool room =
        static_cast<std::size_t>(2 * kA + rows * padded) <= conv_tri_scratch_floats(width, height);
    float* base = room ? ScratchAlign::aligned(scratch) + kA - 1 : scratch;
    const std::ptrdiff_t stride = room ? padded : width;
    const int tail = room ? static_cast<int>(ScratchAlign::round_up(width)) + 1 : width - 1 - L::kLanes;
    auto slot = [&](int j) { return base + static_cast<std::ptrdiff_t>(j % 3) * stride; };
    filter_row(src, slot(0), width, tail);
    for (int y = 0; y + 1 < height; ++y)
      fused(src + (y + 1) * src_stride, slot(y > 0 ? y - 1 : 0), slot(y), slot(y + 1), dst + y * dst_stride, width,
            tail);
    const int last = height - 1;
    column(slot(last > 0 ? last - 1 : 0), slot(last), slot(last), dst + last * dst_stride, width, tail);
  }
};

// ---- radius >= 2 ----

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
  __attribute__((noinline)) static void filter_row(const float* s, int width, int r, float* t1, float* t2, float* x_out) {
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
    int filtered = 0;                                               // rows [0, filtered) are row-filtered
    auto x_row = [&](int j) {                                       // plane row j, row-filtered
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
        if (odd)
          fused_step_any<true>(st, width, norm);
        else
          fused_step_any<false>(st, width, norm);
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

template <class L>
void conv_tri(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
              int height, int radius, float* scratch) {
  const bool odd_alias = src == dst && src_stride != dst_stride;
  if (radius <= 0 || odd_alias) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
    return;
  }
  if (radius == 1) {
    Radius1<L>::run(src, src_stride, dst, dst_stride, width, height, scratch);
    return;
  }
  const TreeLayout layout = TreeLayout::of(width, height, radius);
  if (layout.floats > conv_tri_scratch_floats(width, height) || radius / 2 + 1 > Tree<L>::kMaxTerms) {
    scalar::conv_tri(src, src_stride, dst, dst_stride, width, height, radius, scratch);
    return;
  }
  Tree<L>::run(src, src_stride, dst, dst_stride, width, height, radius, scratch, layout);
}

}  // namespace ubd::conv_tri_vector
