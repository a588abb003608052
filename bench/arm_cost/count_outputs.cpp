// Native counters of the outputs each kernel-table entry produces per frame, for
// bench/arm_cost.py: linked into frame_driver with -Wl,--wrap=<scalar kernel> for every
// scalar table entry (the driver forces the scalar ISA), so each call through the tables
// lands in a __wrap_ function that counts its outputs and calls the kernel. Units: pixels
// (luv, gray, conv_tri, grad_mag*, grad_mag_norm, grad_hist*, lbp, multiply), cells
// (aggregate), output samples (resample), tree evaluations (cascade_depth2: the scalar walk
// repeated here), multiply-adds (dot, matvec). x86-64 Itanium-ABI names (native build only).
// Calls one scalar kernel makes to another in a different object are wrapped too: where the
// NEON kernel makes the same calls (resample_smooth's composition) they are its work; where
// it does not (matvec's dots) they are not counted.
#include <cstdio>
#include <map>
#include <string>

#include "simd/cascade_kernels.h"
#include "simd/channel_kernels.h"

namespace {

int g_phase = 0;
// scalar::matvec calls scalar::dot (another object, so wrapped too) once per row; the NEON
// matvec does not: those dots are matvec's outputs, not dot's.
bool g_in_matvec = false;
std::map<std::string, double>& counts(int phase) {
  static std::map<std::string, double> c[4];
  return c[phase];
}
void add(const std::string& kernel, double outputs) {
  if (g_phase == 0) return;
  counts(g_phase)[kernel] += outputs;
  counts(g_phase)[kernel + " calls"] += 1;
}

// Trees the soft cascade evaluates over a grid (scalar::cascade_depth2's walk).
double depth2_trees(const ubd::CascadeDepth2Model& m, const ubd::CascadeGrid& g) {
  double trees = 0;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const float* w = g.origin + r * g.row_step + c * g.col_step;
      float h = 0;
      for (int t = 0; t < m.tree_count; ++t) {
        const ubd::CascadeDepth2Tree& tree = m.trees[t];
        const std::uint32_t* o = m.offsets + 3 * static_cast<std::size_t>(t);
        const int node = w[o[0]] < tree.threshold[0] ? 1 : 2;
        h += tree.leaf[(node - 1) * 2 + (w[o[node]] < tree.threshold[node] ? 0 : 1)];
        ++trees;
        if (h <= tree.stage_threshold) break;
      }
    }
  return trees;
}

}  // namespace

extern "C" void arm_cost_count_phase(int phase) { g_phase = phase; }
extern "C" void arm_cost_print_counts() {
  for (int p = 1; p < 4; ++p)
    for (const auto& [k, v] : counts(p)) std::printf("count %d %s %.0f\n", p, k.c_str(), v);
}

using ubd::PixelLayout;
using ubd::ResampleAxis;
using u8 = std::uint8_t;
using std::ptrdiff_t;

// WRAP(mangled, return type, (parameters), (arguments), counting statement)
#define WRAP(name, ret, params, args, count) \
  extern "C" ret __real_##name params;       \
  extern "C" ret __wrap_##name params {      \
    count;                                   \
    return __real_##name args;               \
  }

#define LUV_P (const u8* s, ptrdiff_t ss, PixelLayout l, int w, int h, float* a, float* b, float* c, ptrdiff_t ds)
#define LUV_A (s, ss, l, w, h, a, b, c, ds)
WRAP(_ZN3ubd6scalar3luvEPKhlNS_11PixelLayoutEiiPfS4_S4_l, void, LUV_P, LUV_A, add("luv", double(w) * h))
WRAP(_ZN3ubd6scalar8portable3luvEPKhlNS_11PixelLayoutEiiPfS5_S5_l, void, LUV_P, LUV_A, add("luv", double(w) * h))
WRAP(_ZN3ubd6scalar4grayEPKhlNS_11PixelLayoutEiiPfl, void,
     (const u8* s, ptrdiff_t ss, PixelLayout l, int w, int h, float* d, ptrdiff_t ds), (s, ss, l, w, h, d, ds),
     add("gray", double(w) * h))
WRAP(_ZN3ubd6scalar8conv_triEPKflPfliiiS3_, void,
     (const float* s, ptrdiff_t ss, float* d, ptrdiff_t ds, int w, int h, int r, float* t), (s, ss, d, ds, w, h, r, t),
     add("conv_tri", double(w) * h);
     add("conv_tri r" + std::to_string(r), double(w) * h))
#define GM_P (const float* const* p, int n, ptrdiff_t ss, int w, int h, float* m, float* o, ptrdiff_t ds)
#define GM_A (p, n, ss, w, h, m, o, ds)
WRAP(_ZN3ubd6scalar8grad_magEPKPKfiliiPfS5_l, void, GM_P, GM_A, add("grad_mag", double(w) * h))
WRAP(_ZN3ubd6scalar8portable8grad_magEPKPKfiliiPfS6_l, void, GM_P, GM_A, add("grad_mag", double(w) * h))
#define GMB_P \
  (const float* const* p, int n, ptrdiff_t ss, int w, int h, bool a, bool b, float* m, float* o, ptrdiff_t ds)
#define GMB_A (p, n, ss, w, h, a, b, m, o, ds)
WRAP(_ZN3ubd6scalar13grad_mag_bandEPKPKfiliibbPfS5_l, void, GMB_P, GMB_A, add("grad_mag", double(w) * h))
WRAP(_ZN3ubd6scalar8portable13grad_mag_bandEPKPKfiliibbPfS6_l, void, GMB_P, GMB_A, add("grad_mag", double(w) * h))
#define GMI_P (const float* const* p, int n, ptrdiff_t ss, int w, int h, bool a, bool b, float* m, int* o, ptrdiff_t ds)
WRAP(_ZN3ubd6scalar24grad_mag_band_acos_indexEPKPKfiliibbPfPil, void, GMI_P, GMB_A, add("grad_mag", double(w) * h))
WRAP(_ZN3ubd6scalar8portable24grad_mag_band_acos_indexEPKPKfiliibbPfPil, void, GMI_P, GMB_A,
     add("grad_mag", double(w) * h))
#define NORM_P (float* m, const float* s, ptrdiff_t st, int w, int h, float c)
#define NORM_A (m, s, st, w, h, c)
WRAP(_ZN3ubd6scalar13grad_mag_normEPfPKfliif, void, NORM_P, NORM_A, add("grad_mag_norm", double(w) * h))
WRAP(_ZN3ubd6scalar8portable13grad_mag_normEPfPKfliif, void, NORM_P, NORM_A, add("grad_mag_norm", double(w) * h))
WRAP(_ZN3ubd6scalar9grad_histEPKfS2_liiiiPflm, void,
     (const float* m, const float* o, ptrdiff_t ss, int w, int h, int b, int n, float* d, ptrdiff_t hs,
      unsigned long cs),
     (m, o, ss, w, h, b, n, d, hs, cs), add("grad_hist", double(w) * h))
WRAP(_ZN3ubd6scalar20grad_hist_acos_indexEPKfPKiliiiiPflm, void,
     (const float* m, const int* o, ptrdiff_t ss, int w, int h, int b, int n, float* d, ptrdiff_t hs, unsigned long cs),
     (m, o, ss, w, h, b, n, d, hs, cs), add("grad_hist", double(w) * h))
WRAP(_ZN3ubd6scalar3lbpEPKfliiPfl, void, (const float* g, ptrdiff_t ss, int w, int h, float* d, ptrdiff_t ds),
     (g, ss, w, h, d, ds), add("lbp", double(w) * h))
WRAP(_ZN3ubd6scalar9aggregateEPKfliiifPfl, void,
     (const float* s, ptrdiff_t ss, int cw, int ch, int k, float f, float* d, ptrdiff_t ds),
     (s, ss, cw, ch, k, f, d, ds), add("aggregate", double(cw) * ch))
WRAP(_ZN3ubd6scalar8resampleEPKflPflRKNS_12ResampleAxisES6_fS3_, void,
     (const float* s, ptrdiff_t ss, float* d, ptrdiff_t ds, const ResampleAxis& x, const ResampleAxis& y, float r,
      float* t),
     (s, ss, d, ds, x, y, r, t), add("resample", double(x.dst_len) * y.dst_len))
WRAP(_ZN3ubd6scalar8multiplyEPfliif, void, (float* d, ptrdiff_t s, int w, int h, float f), (d, s, w, h, f),
     add("multiply", double(w) * h))
WRAP(_ZN3ubd6scalar14cascade_depth2ERKNS_18CascadePackedModelILi2EEERKNS_11CascadeGridEPNS_10CascadeHitEi, int,
     (const ubd::CascadeDepth2Model& m, const ubd::CascadeGrid& g, ubd::CascadeHit* hits, int cap), (m, g, hits, cap),
     add("cascade_depth2", depth2_trees(m, g));
     add("cascade windows", double(g.rows) * g.cols))
WRAP(_ZN3ubd6scalar3dotEPKfS2_m, float, (const float* a, const float* b, unsigned long n), (a, b, n),
     if (!g_in_matvec) add("linalg_dot", double(n)))
extern "C" void __real__ZN3ubd6scalar6matvecEPKfmmmS2_Pf(const float* a, unsigned long r, unsigned long c,
                                                         unsigned long s, const float* x, float* y);
extern "C" void __wrap__ZN3ubd6scalar6matvecEPKfmmmS2_Pf(const float* a, unsigned long r, unsigned long c,
                                                         unsigned long s, const float* x, float* y) {
  add("linalg_matvec", double(r) * c);
  g_in_matvec = true;
  __real__ZN3ubd6scalar6matvecEPKfmmmS2_Pf(a, r, c, s, x, y);
  g_in_matvec = false;
}
