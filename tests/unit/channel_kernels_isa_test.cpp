// Every compiled-in ISA's channel kernels against the scalar reference (the specification,
// simd/channels/*/*_scalar.cpp), on random inputs of awkward sizes and on the real images of tests/golden.
//
// Equality: every kernel is asserted BIT-EXACT (float bit patterns compared); no kernel
// needs a tolerance. The vector kernels keep the scalar operation order (separate
// multiply and add, compiler contraction into FMA switched off in the kernel files as in
// the scalar ones), reproduce the reference's rcp/rsqrt with the same values (table
// lookups, or rcpps/rsqrtps where a run-time check found them equal: both modes are
// tested on x86), and accumulate histograms, block sums and resampling taps in the scalar
// order. Both arithmetics (simd/arithmetic.h) are tested: each ISA's portable table against
// the scalar portable table (correctly rounded division and sqrt: no tables, no modes).
// Out of scope: ARMv7 NEON flushes denormals to zero, the scalar VFP code does not, so the
// two could differ where an intermediate is denormal (< 1.2e-38). Real channel data never
// gets there; the tiny-gradient test below does, and passes because such lanes end in the
// same clamped 1/|G| either way.
//
// Every output is written into a plane whose stride exceeds its width and whose rows start
// off any vector alignment; the padding holds a sentinel that must survive (no kernel
// writes outside its rows). (Per-kernel timings: bench/channels_bench, not a test.)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "simd/channel_kernels.h"
#include "simd/isa.h"
#include "tests/support/isa_under_test.h"
#include "tests/support/resample_axis.h"
#include "tests/support/test_data.h"
#ifdef UBD_HAVE_AVX2
#include "simd/channels/approx/approx_control_avx2.h"
#endif
#ifdef UBD_HAVE_SSE41
#include "simd/channels/approx/approx_control_sse41.h"
#endif

namespace ubd {
namespace {

constexpr float kSentinel = -12345.5f;

std::vector<Isa> vector_isas() { return test::available_vector_isas(); }

// The x86 kernels emulate the reference rcp/rsqrt either with the hardware instruction
// (where it was checked to agree on this CPU) or with table lookups: both are tested, and
// so is the portable arithmetic. Each variant is entered by `for (Isa isa : var.enter())`,
// which sets that mode; scalar_k() and kernels() then give that arithmetic's tables.
std::string g_variant;  // appended to failure tags
Arithmetic g_arith = Arithmetic::kReference;
struct Variant {
  Isa isa;
  bool tables_only;
  Arithmetic arith;
  std::vector<Isa> enter() const {
#ifdef UBD_HAVE_AVX2
    avx2::allow_approx_hardware(!tables_only);
#endif
#ifdef UBD_HAVE_SSE41
    sse41::allow_approx_hardware(!tables_only);
#endif
    g_arith = arith;
    g_variant = arith == Arithmetic::kPortable ? " [portable]" : tables_only ? " [tables]" : "";
    return {isa};
  }
};
std::vector<Variant> variants() {
  std::vector<Variant> out;
  for (Isa isa : vector_isas()) {
    out.push_back({isa, false, Arithmetic::kPortable});
    // Tables next, so that the default (reference, instruction allowed) is what remains.
#ifdef UBD_HAVE_AVX2
    // AVX-512 shares the AVX2 state (simd/channels/approx/approx_state.h) and its switch.
    if ((isa == Isa::Avx2 || isa == Isa::Avx512) && avx2::approx_hardware_agrees())
      out.push_back({isa, true, Arithmetic::kReference});
#endif
#ifdef UBD_HAVE_SSE41
    if (isa == Isa::Sse41 && sse41::approx_hardware_agrees()) out.push_back({isa, true, Arithmetic::kReference});
#endif
    out.push_back({isa, false, Arithmetic::kReference});
  }
  return out;
}

const ChannelKernels& scalar_k() { return channel_kernels_for(Isa::Scalar, g_arith); }
const ChannelKernels& kernels(Isa isa) { return channel_kernels_for(isa, g_arith); }

std::uint32_t bits(float f) { return test::float_bits(f); }

// A float plane of width x height with a row stride larger than the width and a first
// element that is deliberately not 16/32-byte aligned. Everything outside the rows holds
// the sentinel.
struct Plane {
  int width = 0, height = 0;
  std::ptrdiff_t stride = 0;
  std::vector<float> storage;
  int offset = 1;

  Plane() = default;
  Plane(int w, int h, int extra = 3, int off = 1) : width(w), height(h), stride(w + extra), offset(off) {
    storage.assign(static_cast<std::size_t>(stride) * (h + 1) + off + 16, kSentinel);
  }
  float* data() { return storage.data() + offset; }
  const float* data() const { return storage.data() + offset; }
  float& at(int x, int y) { return data()[y * stride + x]; }
  float at(int x, int y) const { return data()[y * stride + x]; }
};

// Bit-exact comparison of the rows, and the sentinel check of both planes' padding.
::testing::AssertionResult same_plane(const Plane& ref, const Plane& got, const std::string& what) {
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      if (bits(ref.at(x, y)) != bits(got.at(x, y)))
        return ::testing::AssertionFailure()
               << what << ": (" << x << "," << y << ") scalar " << ref.at(x, y) << " simd " << got.at(x, y) << " ("
               << ref.width << "x" << ref.height << ")";
  for (std::size_t i = 0; i < got.storage.size(); ++i) {
    const std::ptrdiff_t e = static_cast<std::ptrdiff_t>(i) - got.offset;
    const bool inside = e >= 0 && e / got.stride < got.height && e % got.stride < got.width;
    if (!inside && bits(got.storage[i]) != bits(kSentinel))
      return ::testing::AssertionFailure() << what << ": wrote outside the plane at element " << e;
  }
  return ::testing::AssertionSuccess();
}

Plane random_plane(int w, int h, std::mt19937* rng, float lo = 0.f, float hi = 1.f, int levels = 0) {
  Plane p(w, h);
  std::uniform_real_distribution<float> u(lo, hi);
  std::uniform_int_distribution<int> q(0, levels > 0 ? levels : 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p.at(x, y) = levels > 0 ? lo + (hi - lo) * static_cast<float>(q(*rng)) / static_cast<float>(levels) : u(*rng);
  return p;
}

// Widths and heights around every vector width, plus a camera frame.
struct Size {
  int w, h;
};
const Size kSizes[] = {{1, 1},   {1, 17},  {17, 1},  {2, 2},   {3, 5},   {4, 4},   {5, 3},    {7, 9},
                       {8, 8},   {9, 7},   {12, 12}, {15, 13}, {16, 16}, {17, 19}, {23, 29},  {31, 8},
                       {32, 33}, {33, 31}, {47, 5},  {63, 64}, {65, 66}, {97, 41}, {640, 480}};

// ---- interleaved 8-bit images ----

struct Layout {
  const char* name;
  PixelLayout layout;
};
// Two bytes per pixel (grey and alpha, and two components spread over R, G, B) as well:
// the AVX kernels load them through their own paths (pixel_bytes.h, PixelBytes16).
const Layout kLayouts[] = {{"rgb", {3, 0, 1, 2}},    {"bgr", {3, 2, 1, 0}},  {"rgba", {4, 0, 1, 2}},
                           {"bgra", {4, 2, 1, 0}},   {"grey", {1, 0, 0, 0}}, {"grey+alpha", {2, 0, 0, 0}},
                           {"2 bytes", {2, 1, 0, 1}}};

struct Bytes {
  int width = 0, height = 0, bpp = 3;
  std::ptrdiff_t stride = 0;
  std::vector<std::uint8_t> storage;
  int offset = 3;  // rows start off alignment
  const std::uint8_t* data() const { return storage.data() + offset; }
  std::uint8_t* data() { return storage.data() + offset; }
};

Bytes random_bytes(int w, int h, int bpp, std::mt19937* rng) {
  Bytes b;
  b.width = w;
  b.height = h;
  b.bpp = bpp;
  b.stride = static_cast<std::ptrdiff_t>(w) * bpp + 5;
  // The buffer ends exactly at the last pixel: a kernel reading past the row would be
  // caught by ASan (and reads nothing useful otherwise).
  b.storage.resize(static_cast<std::size_t>(b.offset + b.stride * (h - 1) + static_cast<std::ptrdiff_t>(w) * bpp));
  for (auto& v : b.storage) v = static_cast<std::uint8_t>((*rng)() & 0xff);
  return b;
}

// ---- the per-kernel comparisons (each kernel fed identical inputs) ----

::testing::AssertionResult check_luv(Isa isa, const Bytes& img, PixelLayout layout, const std::string& what) {
  const int w = img.width, h = img.height;
  Plane rl(w, h), ru(w, h), rv(w, h), gl(w, h), gu(w, h), gv(w, h);
  scalar_k().luv(img.data(), img.stride, layout, w, h, rl.data(), ru.data(), rv.data(), rl.stride);
  kernels(isa).luv(img.data(), img.stride, layout, w, h, gl.data(), gu.data(), gv.data(), gl.stride);
  if (auto r = same_plane(rl, gl, what + " L"); !r) return r;
  if (auto r = same_plane(ru, gu, what + " U"); !r) return r;
  return same_plane(rv, gv, what + " V");
}

::testing::AssertionResult check_gray(Isa isa, const Bytes& img, PixelLayout layout, const std::string& what) {
  const int w = img.width, h = img.height;
  Plane r(w, h), g(w, h);
  scalar_k().gray(img.data(), img.stride, layout, w, h, r.data(), r.stride);
  kernels(isa).gray(img.data(), img.stride, layout, w, h, g.data(), g.stride);
  return same_plane(r, g, what);
}

::testing::AssertionResult check_conv_tri(Isa isa, const Plane& src, int radius, const std::string& what) {
  const int w = src.width, h = src.height;
  std::vector<float> scratch(conv_tri_scratch_floats(w, h) + 8, kSentinel);
  Plane r(w, h), g(w, h);
  scalar_k().conv_tri(src.data(), src.stride, r.data(), r.stride, w, h, radius, scratch.data());
  kernels(isa).conv_tri(src.data(), src.stride, g.data(), g.stride, w, h, radius, scratch.data());
  if (auto res = same_plane(r, g, what); !res) return res;
  // In place (dst == src), as the contract allows.
  Plane in_place = src;
  kernels(isa).conv_tri(in_place.data(), in_place.stride, in_place.data(), in_place.stride, w, h, radius,
                        scratch.data());
  return same_plane(r, in_place, what + " in place");
}

::testing::AssertionResult check_grad_mag(Isa isa, const std::vector<const Plane*>& planes, bool with_ori,
                                          const std::string& what) {
  const int w = planes[0]->width, h = planes[0]->height;
  const float* ptrs[3];
  for (std::size_t i = 0; i < planes.size(); ++i) ptrs[i] = planes[i]->data();
  Plane rm(w, h, 5, 3), ro(w, h, 5, 3), gm(w, h, 5, 3), go(w, h, 5, 3);
  const int n = static_cast<int>(planes.size());
  scalar_k().grad_mag(ptrs, n, planes[0]->stride, w, h, rm.data(), with_ori ? ro.data() : nullptr, rm.stride);
  kernels(isa).grad_mag(ptrs, n, planes[0]->stride, w, h, gm.data(), with_ori ? go.data() : nullptr, gm.stride);
  if (auto r = same_plane(rm, gm, what + " mag"); !r) return r;
  return same_plane(ro, go, what + " ori");
}

// grad_mag_band on `rows` rows starting at plane row 1 (so that both neighbour rows are
// readable whatever the flags say), against scalar.
::testing::AssertionResult check_grad_mag_band(Isa isa, const std::vector<const Plane*>& planes, int rows,
                                               bool row_above, bool row_below, bool with_ori, const std::string& what) {
  const int w = planes[0]->width;
  const std::ptrdiff_t stride = planes[0]->stride;
  const float* ptrs[3];
  for (std::size_t i = 0; i < planes.size(); ++i) ptrs[i] = planes[i]->data() + stride;
  Plane rm(w, rows, 5, 3), ro(w, rows, 5, 3), gm(w, rows, 5, 3), go(w, rows, 5, 3);
  const int n = static_cast<int>(planes.size());
  scalar_k().grad_mag_band(ptrs, n, stride, w, rows, row_above, row_below, rm.data(), with_ori ? ro.data() : nullptr,
                           rm.stride);
  kernels(isa).grad_mag_band(ptrs, n, stride, w, rows, row_above, row_below, gm.data(), with_ori ? go.data() : nullptr,
                             gm.stride);
  const std::string flags = std::string(row_above ? " above" : "") + (row_below ? " below" : "");
  if (auto r = same_plane(rm, gm, what + flags + " mag"); !r) return r;
  if (auto r = same_plane(ro, go, what + flags + " ori"); !r) return r;
  if (!with_ori) return ::testing::AssertionSuccess();
  // The acos-index form: the same magnitudes, and the indices of the scalar kernel's.
  std::vector<std::int32_t> ri(static_cast<std::size_t>(rm.stride) * rows, -1), gi = ri;
  Plane rm2(w, rows, 5, 3), gm2(w, rows, 5, 3);
  scalar_k().grad_mag_band_acos_index(ptrs, n, stride, w, rows, row_above, row_below, rm2.data(), ri.data(), rm.stride);
  kernels(isa).grad_mag_band_acos_index(ptrs, n, stride, w, rows, row_above, row_below, gm2.data(), gi.data(),
                                        gm.stride);
  if (auto r = same_plane(rm, gm2, what + flags + " mag (acos index form)"); !r) return r;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * rm.stride + x;
      if (ri[i] != gi[i] || bits(grad_acos_table()[ri[i]]) != bits(ro.at(x, y)))
        return ::testing::AssertionFailure() << what << flags << ": acos index at (" << x << "," << y << ") scalar "
                                             << ri[i] << " simd " << gi[i] << " angle " << ro.at(x, y);
    }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult check_grad_mag_norm(Isa isa, const Plane& mag, const Plane& smooth, const std::string& what,
                                               float norm_const = 0.005f) {
  Plane r = mag, g = mag;
  scalar_k().grad_mag_norm(r.data(), smooth.data(), r.stride, r.width, r.height, norm_const);
  kernels(isa).grad_mag_norm(g.data(), smooth.data(), g.stride, g.width, g.height, norm_const);
  return same_plane(r, g, what);
}

::testing::AssertionResult check_grad_hist(Isa isa, const Plane& mag, const Plane& ori, int bin, int orients,
                                           const std::string& what) {
  const int cw = mag.width / bin, ch = mag.height / bin;
  if (cw == 0 || ch == 0) return ::testing::AssertionSuccess();
  // All orientation planes in one Plane: rows of plane k start at k * channel_stride.
  const std::ptrdiff_t hist_stride = cw + 2;
  const std::size_t channel_stride = static_cast<std::size_t>(hist_stride) * ch + 1;
  std::vector<float> r(channel_stride * orients + 9, kSentinel), g = r;
  scalar_k().grad_hist(mag.data(), ori.data(), mag.stride, mag.width, mag.height, bin, orients, r.data() + 1,
                       hist_stride, channel_stride);
  kernels(isa).grad_hist(mag.data(), ori.data(), mag.stride, mag.width, mag.height, bin, orients, g.data() + 1,
                         hist_stride, channel_stride);
  // Compare the whole storage: cells, and untouched padding between rows and planes.
  for (std::size_t i = 0; i < r.size(); ++i)
    if (bits(r[i]) != bits(g[i]))
      return ::testing::AssertionFailure() << what << ": element " << i << " scalar " << r[i] << " simd " << g[i];
  return ::testing::AssertionSuccess();
}

// grad_hist_acos_index against scalar, and against scalar grad_hist of the looked-up angles.
::testing::AssertionResult check_grad_hist_acos_index(Isa isa, const Plane& mag, const std::vector<std::int32_t>& index,
                                                      int bin, int orients, const std::string& what) {
  const int cw = mag.width / bin, ch = mag.height / bin;
  if (cw == 0 || ch == 0) return ::testing::AssertionSuccess();
  const std::ptrdiff_t hist_stride = cw + 2;
  const std::size_t channel_stride = static_cast<std::size_t>(hist_stride) * ch + 1;
  std::vector<float> r(channel_stride * orients + 9, kSentinel), g = r, a = r;
  Plane angles = mag;
  for (int y = 0; y < mag.height; ++y)
    for (int x = 0; x < mag.width; ++x) angles.at(x, y) = grad_acos_table()[index[y * mag.stride + x]];
  scalar_k().grad_hist(mag.data(), angles.data(), mag.stride, mag.width, mag.height, bin, orients, a.data() + 1,
                       hist_stride, channel_stride);
  scalar_k().grad_hist_acos_index(mag.data(), index.data(), mag.stride, mag.width, mag.height, bin, orients,
                                  r.data() + 1, hist_stride, channel_stride);
  kernels(isa).grad_hist_acos_index(mag.data(), index.data(), mag.stride, mag.width, mag.height, bin, orients,
                                    g.data() + 1, hist_stride, channel_stride);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (bits(a[i]) != bits(r[i]))
      return ::testing::AssertionFailure()
             << what << ": element " << i << " scalar from angles " << a[i] << " scalar from indices " << r[i];
    if (bits(r[i]) != bits(g[i]))
      return ::testing::AssertionFailure() << what << ": element " << i << " scalar " << r[i] << " simd " << g[i];
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult check_lbp(Isa isa, const Plane& gray, const std::string& what) {
  Plane r(gray.width, gray.height), g(gray.width, gray.height);
  scalar_k().lbp(gray.data(), gray.stride, gray.width, gray.height, r.data(), r.stride);
  kernels(isa).lbp(gray.data(), gray.stride, gray.width, gray.height, g.data(), g.stride);
  return same_plane(r, g, what);
}

::testing::AssertionResult check_aggregate(Isa isa, const Plane& src, int shrink, const std::string& what) {
  const int cw = src.width / shrink, ch = src.height / shrink;
  if (cw == 0 || ch == 0) return ::testing::AssertionSuccess();
  const float mult = 1.0f / static_cast<float>(shrink * shrink);
  Plane r(cw, ch), g(cw, ch);
  scalar_k().aggregate(src.data(), src.stride, cw, ch, shrink, mult, r.data(), r.stride);
  kernels(isa).aggregate(src.data(), src.stride, cw, ch, shrink, mult, g.data(), g.stride);
  return same_plane(r, g, what);
}

using test::Axis;

::testing::AssertionResult check_resample(Isa isa, const Plane& src, int dw, int dh, float ratio,
                                          const std::string& what) {
  Axis ax(src.width, dw), ay(src.height, dh);
  std::vector<float> scratch(resample_scratch_floats(ax.axis, ay.axis) + 8, kSentinel);
  Plane r(dw, dh), g(dw, dh);
  scalar_k().resample(src.data(), src.stride, r.data(), r.stride, ax.axis, ay.axis, ratio, scratch.data());
  kernels(isa).resample(src.data(), src.stride, g.data(), g.stride, ax.axis, ay.axis, ratio, scratch.data());
  return same_plane(r, g, what);
}

::testing::AssertionResult check_multiply(Isa isa, const Plane& src, float factor, const std::string& what) {
  Plane r = src, g = src;
  scalar_k().multiply(r.data(), r.stride, r.width, r.height, factor);
  kernels(isa).multiply(g.data(), g.stride, g.width, g.height, factor);
  return same_plane(r, g, what);
}

std::string tag(Isa isa, const char* kernel, int w, int h, const std::string& extra = "") {
  return std::string(isa_name(isa)) + g_variant + " " + kernel + " " + std::to_string(w) + "x" + std::to_string(h) +
         (extra.empty() ? "" : " " + extra);
}

#define UBD_REQUIRE_VECTOR_ISA() \
  if (vector_isas().empty()) GTEST_SKIP() << "only the scalar channel kernels are compiled in"

// ---- random inputs ----

#if defined(UBD_HAVE_AVX2) && defined(UBD_HAVE_SSE41)
// The 4- and 8-lane checks of rcpps/rsqrtps test the same hardware: they must reach the same
// verdict (else one of them samples the inputs wrongly).
TEST(ChannelKernelsIsa, X86ApproxInstructionCheck) {
  if (!isa_available(Isa::Sse41) || !isa_available(Isa::Avx2)) GTEST_SKIP() << "needs SSE4.1 and AVX2";
  const auto a = std::chrono::steady_clock::now();
  const bool avx2_agrees = avx2::approx_hardware_agrees();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
  const bool sse41_agrees = sse41::approx_hardware_agrees();
  std::printf("rcpps/rsqrtps %s the reference tables on this CPU (check: %.1f ms, once)\n",
              avx2_agrees ? "agree with" : "differ from", ms);
  EXPECT_EQ(avx2_agrees, sse41_agrees);
}
#endif

TEST(ChannelKernelsIsa, LuvAndGrayOnRandomImages) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(1);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes)
        for (const Layout& l : kLayouts) {
          const Bytes img = random_bytes(s.w, s.h, l.layout.bytes_per_pixel, &rng);
          EXPECT_TRUE(check_luv(isa, img, l.layout, tag(isa, "luv", s.w, s.h, l.name)));
          EXPECT_TRUE(check_gray(isa, img, l.layout, tag(isa, "gray", s.w, s.h, l.name)));
        }
}

TEST(ChannelKernelsIsa, LuvOnEveryColour) {
  // Every 8-bit value of each channel, to cover the table and reciprocal edges: a 256 x 256
  // image with (R, G, B) = (x, y, (x + y) & 255) and (x, x ^ y, y).
  UBD_REQUIRE_VECTOR_ISA();
  for (int variant = 0; variant < 2; ++variant) {
    Bytes img;
    img.width = img.height = 256;
    img.stride = 256 * 3;
    img.offset = 0;
    img.storage.resize(256 * 256 * 3);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        std::uint8_t* p = img.storage.data() + y * img.stride + x * 3;
        p[0] = static_cast<std::uint8_t>(x);
        p[1] = static_cast<std::uint8_t>(variant == 0 ? y : x ^ y);
        p[2] = static_cast<std::uint8_t>(variant == 0 ? (x + y) & 255 : y);
      }
    for (const Variant& var : variants())
      for (Isa isa : var.enter()) {
        EXPECT_TRUE(check_luv(isa, img, PixelLayout{3, 0, 1, 2}, tag(isa, "luv", 256, 256, "all colours")));
        EXPECT_TRUE(check_gray(isa, img, PixelLayout{3, 0, 1, 2}, tag(isa, "gray", 256, 256, "all colours")));
      }
  }
}

TEST(ChannelKernelsIsa, LuvOnExtremeColoursInEveryLane) {
  // The corners of the RGB cube, the darkest non-black colours (the smallest LUV
  // denominators, cube-root index 0) and the brightest non-white ones (the top of the
  // table), each at every position of a 16-pixel vector and in the row tails, in every layout.
  // The widths include those where a 64-byte load of the last whole vector ends exactly at
  // the end of the row (48 pixels of 2 bytes, 80 of 1), as close to it as 3-byte pixels allow
  // (38: 2 bytes before) or one byte past it (37, 79: the kernel must not read it; the buffer
  // ends at the last pixel, for ASan).
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(13);
  const std::uint8_t colours[][3] = {
      {0, 0, 0},       {255, 255, 255}, {255, 0, 0},     {0, 255, 0},     {0, 0, 255}, {255, 255, 0},
      {255, 0, 255},   {0, 255, 255},   {1, 0, 0},       {0, 1, 0},       {0, 0, 1},   {1, 1, 1},
      {254, 255, 255}, {255, 254, 255}, {255, 255, 254}, {128, 128, 128}, {0, 0, 3}};
  constexpr int kColours = sizeof colours / sizeof colours[0];
  for (const Layout& l : kLayouts)
    for (int w : {16, 17, 31, 33, 37, 38, 48, 79, 80, 16 * kColours + 7}) {
      const int h = kColours;
      const int bpp = l.layout.bytes_per_pixel;
      Bytes img = random_bytes(w, h, bpp, &rng);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          // Row y shifts the sequence by y, so every colour reaches every lane.
          const std::uint8_t* c = colours[(x + y) % kColours];
          std::uint8_t* p = img.data() + y * img.stride + static_cast<std::ptrdiff_t>(x) * bpp;
          p[l.layout.r] = c[0];
          p[l.layout.g] = c[1];
          p[l.layout.b] = c[2];
        }
      for (const Variant& var : variants())
        for (Isa isa : var.enter())
          EXPECT_TRUE(check_luv(isa, img, l.layout, tag(isa, "luv", w, h, std::string(l.name) + " extreme colours")));
    }
}

TEST(ChannelKernelsIsa, ConvTriOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(2);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane src = random_plane(s.w, s.h, &rng);
        for (int radius = 0; radius <= 8; ++radius)  // every radius to past the 4- and 8-lane ring sizes
          EXPECT_TRUE(check_conv_tri(isa, src, radius, tag(isa, "conv_tri", s.w, s.h, "r" + std::to_string(radius))));
      }
}

TEST(ChannelKernelsIsa, ConvTriOnNarrowTallAndFlatPlanes) {
  // The vector schedule of radius >= 2 needs about 2r + 4 rows (fewer go to the scalar
  // kernel): narrow planes taller than that reach its vector path with rows shorter than a
  // vector, flat ones its fallback; integer-valued planes give exact ties.
  UBD_REQUIRE_VECTOR_ISA();
  const Size sizes[] = {{1, 80},  {2, 70},  {3, 60},   {5, 90},  {7, 41},  {9, 50},
                        {13, 64}, {41, 23}, {129, 37}, {300, 2}, {100, 7}, {250, 11}};
  std::mt19937 rng(12);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : sizes)
        for (int levels : {0, 4}) {
          const Plane src = random_plane(s.w, s.h, &rng, 0.f, 1.f, levels);
          for (int radius = 1; radius <= 8; ++radius)
            EXPECT_TRUE(check_conv_tri(isa, src, radius, tag(isa, "conv_tri", s.w, s.h, "r" + std::to_string(radius))));
        }
  // A radius beyond the scalar kernel's rings (it recomputes every box there).
  const Plane big = random_plane(100, 300, &rng);  // tall enough for the vector schedule
  for (const Variant& var : variants())
    for (Isa isa : var.enter()) EXPECT_TRUE(check_conv_tri(isa, big, 70, tag(isa, "conv_tri", 100, 300, "r70")));
}

// An empty plane (zero rows or zero columns) is filtered as nothing: no element of the
// destination, the rows around it or the scratch is touched, by scalar and by every ISA.
TEST(ChannelKernelsIsa, ConvTriOnEmptyPlanesWritesNothing) {
  constexpr int kStride = 16, kRows = 3;
  std::vector<Isa> isas = vector_isas();
  isas.push_back(Isa::Scalar);
  for (Isa isa : isas)
    for (int radius = 1; radius <= 5; radius += 4)
      for (const Size& s : {Size{0, 4}, Size{8, 0}, Size{0, 0}}) {
        std::vector<float> src(kStride * kRows, 1.0f), dst(kStride * kRows, kSentinel), scratch(64, kSentinel);
        // The destination's first row is row 1, so a write to "row -1" lands in row 0.
        kernels(isa).conv_tri(src.data() + kStride, kStride, dst.data() + kStride, kStride, s.w, s.h, radius,
                              scratch.data());
        for (float v : dst) ASSERT_EQ(bits(v), bits(kSentinel)) << tag(isa, "conv_tri", s.w, s.h, "dst");
        for (float v : scratch) ASSERT_EQ(bits(v), bits(kSentinel)) << tag(isa, "conv_tri", s.w, s.h, "scratch");
      }
}

TEST(ChannelKernelsIsa, GradMagOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(3);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        // Quantised values give flat pixels (zero gradient), ties between planes and exact
        // +-x/y gradients (orientation table edges); continuous values everything else.
        for (int levels : {0, 4}) {
          const Plane a = random_plane(s.w, s.h, &rng, 0.f, 1.f, levels);
          const Plane b = random_plane(s.w, s.h, &rng, 0.f, 1.f, levels);
          const Plane c = random_plane(s.w, s.h, &rng, 0.f, 1.f, levels);
          const std::string q = levels ? "quantised" : "continuous";
          EXPECT_TRUE(check_grad_mag(isa, {&a}, true, tag(isa, "grad_mag", s.w, s.h, "1 plane " + q)));
          EXPECT_TRUE(check_grad_mag(isa, {&a, &b, &c}, true, tag(isa, "grad_mag", s.w, s.h, "3 planes " + q)));
          EXPECT_TRUE(check_grad_mag(isa, {&a, &b}, false, tag(isa, "grad_mag", s.w, s.h, "2 planes, no ori " + q)));
        }
        Plane flat(s.w, s.h);
        for (int y = 0; y < s.h; ++y)
          for (int x = 0; x < s.w; ++x) flat.at(x, y) = 0.25f;
        EXPECT_TRUE(check_grad_mag(isa, {&flat}, true, tag(isa, "grad_mag", s.w, s.h, "flat")));
        // Very small and very large values: exponent handling of the rsqrt/rcp emulation.
        const Plane tiny = random_plane(s.w, s.h, &rng, 0.f, 1e-18f);
        const Plane huge = random_plane(s.w, s.h, &rng, -1e18f, 1e18f);
        EXPECT_TRUE(check_grad_mag(isa, {&tiny, &huge}, true, tag(isa, "grad_mag", s.w, s.h, "tiny/huge")));
      }
}

// Every width up to 40 (the vector kernels switch between a scalar fallback, border-only
// vectors and moved-back interior vectors around 5, 9, 16 and 17 columns) and the heights
// where the top and bottom border rows meet.
TEST(ChannelKernelsIsa, GradMagEveryNarrowWidth) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(31);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (int w = 1; w <= 40; ++w)
        for (int h : {1, 2, 3, 6}) {
          const Plane a = random_plane(w, h, &rng, 0.f, 1.f, w % 3 == 0 ? 4 : 0);
          const Plane b = random_plane(w, h, &rng);
          const Plane c = random_plane(w, h, &rng, -1.f, 1.f);
          EXPECT_TRUE(check_grad_mag(isa, {&a, &b, &c}, true, tag(isa, "grad_mag", w, h, "3 planes")));
          EXPECT_TRUE(check_grad_mag(isa, {&b, &c}, true, tag(isa, "grad_mag", w, h, "2 planes")));
          EXPECT_TRUE(check_grad_mag(isa, {&a}, false, tag(isa, "grad_mag", w, h, "1 plane, no ori")));
        }
}

// Bands of 1 to 5 rows with every combination of neighbour rows, at the widths where the
// vector kernels change path and at a wide one.
TEST(ChannelKernelsIsa, GradMagBandEveryNeighbourRule) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(37);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (int w : {1, 3, 4, 5, 8, 9, 16, 17, 23, 100})
        for (int rows : {1, 2, 3, 5}) {
          const Plane a = random_plane(w, rows + 2, &rng, 0.f, 1.f, w % 3 == 0 ? 4 : 0);
          const Plane b = random_plane(w, rows + 2, &rng);
          const Plane c = random_plane(w, rows + 2, &rng, -1.f, 1.f);
          for (int rule = 0; rule < 4; ++rule) {
            const bool above = (rule & 1) != 0, below = (rule & 2) != 0;
            EXPECT_TRUE(check_grad_mag_band(isa, {&a, &b, &c}, rows, above, below, true,
                                            tag(isa, "grad_mag_band", w, rows, "3 planes")));
            EXPECT_TRUE(check_grad_mag_band(isa, {&b}, rows, above, below, false,
                                            tag(isa, "grad_mag_band", w, rows, "1 plane, no ori")));
            EXPECT_TRUE(check_grad_mag_band(isa, {&c}, rows, above, below, true,
                                            tag(isa, "grad_mag_band", w, rows, "1 plane")));
          }
        }
}

// NaN and infinite input pixels (possible through compute_converted's caller-made planes):
// the orientation index is defined (x86's conversion, clamped into the table) and equal on
// every ISA, so the histogram that looks it up stays inside the table.
TEST(ChannelKernelsIsa, GradMagNanAndInfinitePixelsGiveTableIndices) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(41);
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()};
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (int w : {5, 9, 24, 100}) {
        const int rows = 4;
        Plane a = random_plane(w, rows + 2, &rng), b = random_plane(w, rows + 2, &rng);
        for (int k = 0; k < 6; ++k) {
          a.at((k * 7) % w, 1 + k % rows) = specials[k % 3];
          b.at((k * 5 + 2) % w, 1 + (k + 1) % rows) = specials[(k + 1) % 3];
        }
        const float* ptrs[2] = {a.data() + a.stride, b.data() + b.stride};
        for (int n : {1, 2}) {
          std::vector<std::int32_t> ri(static_cast<std::size_t>(w) * rows), gi(ri.size());
          Plane rm(w, rows, 0, 0), gm(w, rows, 0, 0);
          scalar_k().grad_mag_band_acos_index(ptrs, n, a.stride, w, rows, true, true, rm.data(), ri.data(), rm.stride);
          kernels(isa).grad_mag_band_acos_index(ptrs, n, a.stride, w, rows, true, true, gm.data(), gi.data(),
                                                gm.stride);
          for (std::size_t i = 0; i < ri.size(); ++i) {
            EXPECT_EQ(ri[i], gi[i]) << tag(isa, "grad_mag_band_acos_index", w, rows, std::to_string(n) + " planes")
                                    << " at " << i;
            EXPECT_TRUE(ri[i] >= -kAcosTableSpan && ri[i] < kAcosTableSpan) << ri[i];
          }
        }
      }
}

// Pixel values whose squared gradients are below the 1/|G| clamp (tiny), denormal or zero
// (denormal pixels), on the smallest-normal boundary, overflowing to +inf (huge), or NaN /
// infinite: magnitude and angles bit-exact with scalar at every lane position.
TEST(ChannelKernelsIsa, GradMagTinyDenormalHugeAndNonFinitePixels) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(43);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  struct Range {
    const char* name;
    float lo, hi;
  };
  const Range ranges[] = {{"tiny", 0.f, 1e-12f},
                          {"denormal", 0.f, 1e-39f},
                          {"smallest normal", 0.f, 3e-19f},
                          {"huge", -3e38f, 3e38f},
                          {"mixed sign tiny", -1e-30f, 1e-30f}};
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (int w : {9, 17, 23, 40, 100}) {
        const int rows = 5;
        for (const Range& r : ranges) {
          const Plane a = random_plane(w, rows + 2, &rng, r.lo, r.hi);
          EXPECT_TRUE(
              check_grad_mag_band(isa, {&a}, rows, true, true, true, tag(isa, "grad_mag_band", w, rows, r.name)));
          Plane b = random_plane(w, rows + 2, &rng, r.lo, r.hi), c = random_plane(w, rows + 2, &rng, r.lo, r.hi);
          for (int k = 0; k < 5; ++k) c.at((k * 11 + 3) % w, 1 + k) = k % 3 == 0 ? nan : k % 3 == 1 ? inf : -inf;
          EXPECT_TRUE(check_grad_mag_band(isa, {&a, &b, &c}, rows, true, false, true,
                                          tag(isa, "grad_mag_band", w, rows, std::string(r.name) + " + non-finite")));
          EXPECT_TRUE(check_grad_mag(isa, {&a, &b}, true, tag(isa, "grad_mag", w, rows + 2, r.name)));
        }
      }
}

TEST(ChannelKernelsIsa, GradMagNormOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(4);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane m = random_plane(s.w, s.h, &rng, 0.f, 1.f);
        const Plane sm = random_plane(s.w, s.h, &rng, 0.f, 0.5f);
        EXPECT_TRUE(check_grad_mag_norm(isa, m, sm, tag(isa, "grad_mag_norm", s.w, s.h)));
        const Plane big = random_plane(s.w, s.h, &rng, 0.f, 1e30f);
        EXPECT_TRUE(check_grad_mag_norm(isa, m, big, tag(isa, "grad_mag_norm", s.w, s.h, "large")));
      }
}

// Denominators smooth + c on the reciprocal's special lanes (zero, denormal, negative
// zero, infinite, NaN, beyond 2^125 where the result would flush) among ordinary ones, at
// every lane position, with the engine's constant and with c = 0.
TEST(ChannelKernelsIsa, GradMagNormSpecialDenominators) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(44);
  std::vector<float> specials = {0.f,
                                 -0.f,
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::quiet_NaN(),
                                 1e38f,
                                 -1e38f,
                                 -0.005f};
#if !defined(__arm__)
  // Not on ARMv7, whose NEON flushes denormal inputs to zero (out of scope, see the top).
  specials.insert(specials.end(), {1e-40f, -1e-40f});
#endif
  const int special_count = static_cast<int>(specials.size());
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (int w : {5, 16, 17, 33, 70})
        for (float c : {0.005f, 0.f}) {
          const int h = special_count;
          const Plane m = random_plane(w, h, &rng, 0.f, 1.f);
          Plane sm = random_plane(w, h, &rng, 0.f, 0.5f);
          for (int y = 0; y < h; ++y)
            for (int x = (y * 3) % 7; x < w; x += 7)
              sm.at(x, y) = specials[static_cast<std::size_t>((x + y) % special_count)];
          EXPECT_TRUE(
              check_grad_mag_norm(isa, m, sm, tag(isa, "grad_mag_norm", w, h, "specials c=" + std::to_string(c)), c));
        }
}

TEST(ChannelKernelsIsa, GradHistOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(5);
  const float kPi = 3.14159265f;
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane m = random_plane(s.w, s.h, &rng, 0.f, 1.f);
        Plane o = random_plane(s.w, s.h, &rng, 0.f, kPi - 1e-6f);
        // Bin centres and the top end (wrapping) exactly.
        for (int x = 0; x < s.w; x += 3) o.at(x, 0) = x % 2 ? kPi - 1e-6f : kPi / 6 * static_cast<float>(x % 6);
        for (int bin : {4, 2, 3, 8})
          for (int orients : {6, 2, 4, 9})
            EXPECT_TRUE(check_grad_hist(
                isa, m, o, bin, orients,
                tag(isa, "grad_hist", s.w, s.h, "bin " + std::to_string(bin) + " orients " + std::to_string(orients))));
      }
}

// Indices over the whole table: both clamped ends (pi - 1e-6 and 0), the exact +-1 steps
// and random ones, laid out in the mag plane's stride.
TEST(ChannelKernelsIsa, GradHistAcosIndexOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> any_index(-kAcosTableSpan, kAcosTableSpan - 1);
  const int edges[] = {-kAcosTableSpan,     -kAcosTableSteps - 1, -kAcosTableSteps,  0,
                       kAcosTableSteps - 1, kAcosTableSteps,      kAcosTableSpan - 1};
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane m = random_plane(s.w, s.h, &rng, 0.f, 1.f);
        std::vector<std::int32_t> index(static_cast<std::size_t>(m.stride) * s.h);
        for (std::size_t i = 0; i < index.size(); ++i) index[i] = i % 5 == 0 ? edges[i / 5 % 7] : any_index(rng);
        for (int bin : {4, 2, 3})
          for (int orients : {6, 2, 9})
            EXPECT_TRUE(
                check_grad_hist_acos_index(isa, m, index, bin, orients,
                                           tag(isa, "grad_hist_acos_index", s.w, s.h,
                                               "bin " + std::to_string(bin) + " orients " + std::to_string(orients))));
      }
}

// Every one of the 256 neighbour patterns at least once, inside the vector path: a 3 x (3 * 256)
// plane of 3 x 3 blocks, block k's centre 0.5 and its neighbour p 1 or 0 by bit p of k (the
// order of simd/channels/lbp/lbp_scalar.cpp), so the pixel at column 3k + 1 of row 1 sees pattern k.
TEST(ChannelKernelsIsa, LbpEveryPattern) {
  UBD_REQUIRE_VECTOR_ISA();
  const int dy[8] = {0, -1, -1, -1, 0, 1, 1, 1}, dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  Plane gray(3 * 256, 3);
  for (int k = 0; k < 256; ++k) {
    gray.at(3 * k + 1, 1) = 0.5f;
    for (int p = 0; p < 8; ++p) gray.at(3 * k + 1 + dx[p], 1 + dy[p]) = (k >> p) & 1 ? 1.0f : 0.0f;
  }
  Plane r(gray.width, gray.height);
  scalar_k().lbp(gray.data(), gray.stride, gray.width, gray.height, r.data(), r.stride);
  // The blocks really hold every code: uniform patterns with 0..8 ones and non-uniform ones.
  std::set<float> codes;
  for (int k = 0; k < 256; ++k) codes.insert(r.at(3 * k + 1, 1));
  EXPECT_EQ(codes.size(), 10u);
  // LBP has no reciprocal approximations: the vector ISAs alone, without the [tables] variants.
  for (Isa isa : vector_isas())
    EXPECT_TRUE(check_lbp(isa, gray, tag(isa, "lbp", gray.width, gray.height, "every pattern")));
}

TEST(ChannelKernelsIsa, LbpOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(6);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        EXPECT_TRUE(check_lbp(isa, random_plane(s.w, s.h, &rng), tag(isa, "lbp", s.w, s.h, "continuous")));
        EXPECT_TRUE(check_lbp(isa, random_plane(s.w, s.h, &rng, 0.f, 1.f, 2), tag(isa, "lbp", s.w, s.h, "ties")));
      }
}

TEST(ChannelKernelsIsa, AggregateOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(7);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane src = random_plane(s.w, s.h, &rng);
        for (int shrink : {1, 2, 3, 4, 8})
          EXPECT_TRUE(
              check_aggregate(isa, src, shrink, tag(isa, "aggregate", s.w, s.h, "shrink " + std::to_string(shrink))));
      }
}

TEST(ChannelKernelsIsa, ResampleOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(8);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes) {
        const Plane src = random_plane(s.w, s.h, &rng);
        const int targets[][2] = {{1, 1},
                                  {s.w, s.h},
                                  {std::max(1, s.w / 2), std::max(1, s.h / 2)},
                                  {std::max(1, s.w * 27 / 32), std::max(1, s.h * 27 / 32)},
                                  {std::max(1, s.w * 3 / 7), std::max(1, s.h * 5 / 9)},
                                  {s.w * 2 + 1, s.h + 3},
                                  {std::max(1, s.w - 1), s.h * 3 / 2 + 1}};
        for (const auto& t : targets) {
          if (t[0] > 1400 || t[1] > 1400) continue;
          EXPECT_TRUE(check_resample(
              isa, src, t[0], t[1], 0.87f,
              tag(isa, "resample", s.w, s.h, "to " + std::to_string(t[0]) + "x" + std::to_string(t[1]))));
        }
      }
}

// The ratios the pyramid uses (approximated levels 2^(-i/8) of an exact level, the octave
// step, the upsampled octave) on every row count modulo 4, and the limits of the vector
// row passes: outputs reading more input samples than a stack window holds (extreme
// shrinks) and runs of outputs with more taps than a window's tap list (long enlargements).
TEST(ChannelKernelsIsa, ResamplePyramidRatiosAndRunLimits) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(37);
  for (const Variant& var : variants())
    for (Isa isa : var.enter()) {
      for (int h : {1, 2, 3, 4, 5, 6, 7, 9, 120}) {
        const Plane src = random_plane(160, h, &rng);
        for (int i = 1; i <= 8; ++i) {
          const int dw = static_cast<int>(std::lround(160 * std::pow(2.0, -i / 8.0)));
          const int dh = std::max(1, static_cast<int>(std::lround(h * std::pow(2.0, -i / 8.0))));
          EXPECT_TRUE(
              check_resample(isa, src, dw, dh, 0.93f, tag(isa, "resample", 160, h, "level " + std::to_string(i))));
        }
        EXPECT_TRUE(check_resample(isa, src, 320, 2 * h, 1.f, tag(isa, "resample", 160, h, "octave up")));
      }
      const Plane wide = random_plane(1100, 6, &rng);
      for (int dw : {1, 2, 3, 5})
        EXPECT_TRUE(check_resample(isa, wide, dw, 3, 1.f, tag(isa, "resample", 1100, 6, "to " + std::to_string(dw))));
      const Plane row = random_plane(700, 5, &rng);
      EXPECT_TRUE(check_resample(isa, row, 1395, 5, 1.f, tag(isa, "resample", 700, 5, "to 1395")));
      EXPECT_TRUE(check_resample(isa, row, 699, 4, 1.f, tag(isa, "resample", 700, 5, "to 699")));
    }
}

TEST(ChannelKernelsIsa, MultiplyOnRandomPlanes) {
  UBD_REQUIRE_VECTOR_ISA();
  std::mt19937 rng(9);
  for (const Variant& var : variants())
    for (Isa isa : var.enter())
      for (const Size& s : kSizes)
        EXPECT_TRUE(
            check_multiply(isa, random_plane(s.w, s.h, &rng, -2.f, 2.f), 0.8123f, tag(isa, "multiply", s.w, s.h)));
}

// ---- real images: the channel chain, every stage fed the scalar output of the previous ----

void run_chain_on(const Bytes& img, const std::string& name) {
  const int w = img.width, h = img.height;
  const PixelLayout rgb{3, 0, 1, 2};
  Plane luv[3] = {Plane(w, h), Plane(w, h), Plane(w, h)};
  scalar_k().luv(img.data(), img.stride, rgb, w, h, luv[0].data(), luv[1].data(), luv[2].data(), luv[0].stride);
  Plane gray(w, h);
  scalar_k().gray(img.data(), img.stride, rgb, w, h, gray.data(), gray.stride);
  std::vector<float> scratch(conv_tri_scratch_floats(w, h));
  Plane smooth[3] = {Plane(w, h), Plane(w, h), Plane(w, h)};
  for (int i = 0; i < 3; ++i)
    scalar_k().conv_tri(luv[i].data(), luv[i].stride, smooth[i].data(), smooth[i].stride, w, h, 1, scratch.data());
  const float* src[3] = {smooth[0].data(), smooth[1].data(), smooth[2].data()};
  Plane mag(w, h), ori(w, h), norm(w, h);
  scalar_k().grad_mag(src, 3, smooth[0].stride, w, h, mag.data(), ori.data(), mag.stride);
  scalar_k().conv_tri(mag.data(), mag.stride, norm.data(), norm.stride, w, h, 5, scratch.data());
  Plane mag_n = mag;
  scalar_k().grad_mag_norm(mag_n.data(), norm.data(), mag_n.stride, w, h, 0.005f);
  Plane mag_again(w, h);
  std::vector<std::int32_t> acos_index(static_cast<std::size_t>(mag.stride) * h);
  scalar_k().grad_mag_band_acos_index(src, 3, smooth[0].stride, w, h, false, false, mag_again.data(), acos_index.data(),
                                      mag.stride);

  for (const Variant& var : variants())
    for (Isa isa : var.enter()) {
      const std::string t = std::string(isa_name(isa)) + g_variant + " " + name + " ";
      EXPECT_TRUE(check_luv(isa, img, rgb, t + "luv"));
      EXPECT_TRUE(check_gray(isa, img, rgb, t + "gray"));
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(check_conv_tri(isa, luv[i], 1, t + "conv_tri r1"));
      EXPECT_TRUE(check_grad_mag(isa, {&smooth[0], &smooth[1], &smooth[2]}, true, t + "grad_mag"));
      EXPECT_TRUE(check_conv_tri(isa, mag, 5, t + "conv_tri r5"));
      for (int radius : {2, 3, 4, 6})
        EXPECT_TRUE(check_conv_tri(isa, luv[1], radius, t + "conv_tri r" + std::to_string(radius)));
      EXPECT_TRUE(check_grad_mag_norm(isa, mag, norm, t + "grad_mag_norm"));
      EXPECT_TRUE(check_grad_hist(isa, mag_n, ori, 4, 6, t + "grad_hist"));
      EXPECT_TRUE(check_grad_hist_acos_index(isa, mag_n, acos_index, 4, 6, t + "grad_hist_acos_index"));
      EXPECT_TRUE(check_lbp(isa, gray, t + "lbp"));
      for (int i = 0; i < 3; ++i) EXPECT_TRUE(check_aggregate(isa, smooth[i], 4, t + "aggregate luv"));
      EXPECT_TRUE(check_aggregate(isa, mag_n, 4, t + "aggregate mag"));
      // Resampling as the pyramid does: the image to the next octave, channels to the
      // approximated scales in between (and an enlargement).
      EXPECT_TRUE(check_resample(isa, luv[0], std::max(1, w / 2), std::max(1, h / 2), 1.f, t + "resample octave"));
      EXPECT_TRUE(
          check_resample(isa, mag_n, std::max(1, w * 27 / 32), std::max(1, h * 27 / 32), 0.93f, t + "resample approx"));
      EXPECT_TRUE(check_resample(isa, mag_n, w + w / 3, h + h / 5, 1.07f, t + "resample enlarge"));
      EXPECT_TRUE(check_multiply(isa, mag_n, 0.917f, t + "multiply"));
    }
}

TEST(ChannelKernelsIsa, RealImage640x480) {
  UBD_REQUIRE_VECTOR_ISA();
  test::RgbImage img;
  ASSERT_TRUE(test::read_ppm(test::data_path("golden/test640x480.ppm"), &img));
  Bytes b;
  b.width = img.width;
  b.height = img.height;
  b.stride = static_cast<std::ptrdiff_t>(img.width) * 3;
  b.offset = 0;
  b.storage = img.pixels;
  run_chain_on(b, "test640x480");
}

TEST(ChannelKernelsIsa, RealImageChnsSmall) {
  UBD_REQUIRE_VECTOR_ISA();
  // 64 x 48 x 3 uint8, column-major (Matlab): element (r, c, k) at r + c*64 + k*64*48.
  const std::vector<std::uint8_t> cm = test::read_bytes(test::data_path("golden/chns_small/input_uint8.bin"));
  const int h = 64, w = 48;
  ASSERT_EQ(cm.size(), static_cast<std::size_t>(h * w * 3));
  Bytes b;
  b.width = w;
  b.height = h;
  b.stride = w * 3 + 7;
  b.offset = 1;
  b.storage.assign(static_cast<std::size_t>(b.offset + b.stride * h), 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      for (int k = 0; k < 3; ++k)
        b.data()[r * b.stride + c * 3 + k] = cm[static_cast<std::size_t>(r + c * h + k * h * w)];
  run_chain_on(b, "chns_small");
}

}  // namespace
}  // namespace ubd
