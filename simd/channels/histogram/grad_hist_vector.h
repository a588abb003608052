// Orientation histograms for the vector ISAs, bin = 4 (the engine's shrink) and 2..16
// orientations: one schedule, bound per ISA by grad_hist_<isa>.cpp (SSE4.1, AVX2, AVX-512,
// NEON). kLanes cells at a time, one cell per lane (4 consecutive cells of a
// row read as "pixel j of cells 0..kLanes-1"); other bin sizes go to scalar. Include it
// after simd/lanes/fp_contract_off.h (no FMA contraction), and only from those files.
//
// Bit-exact with simd/channels/histogram/grad_hist_scalar.cpp: per pixel the quantisation of
// simd/channels/histogram/grad_hist_pixel.h; every (cell, bin) accumulator receives the pixel contributions in
// the scalar order (rows of the cell top to bottom, pixels left to right). A pixel adds +0
// to the bins it does not touch, which leaves any sum unchanged (an accumulator starts at +0
// and can never become -0), so adding a masked vector to every bin equals the scalar's two
// scattered adds. (With 1 orientation both adds hit the same bin: scalar.)
//
// The orientations come as angles (grad_hist) or as acos table indices
// (grad_hist_acos_index), looked up here by plain loads straight into the transposed layout
// (no gather: slower than loads on the CPUs measured).
//
// The lane policy L: simd/lanes/lanes_<isa>.h (kLanes cells per vector, load_cells_transposed,
// lookup_cells_transposed, the arithmetic, and the lane masks M: zero_above, equal, bin_value).
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/channel_kernels.h"
#include "simd/channels/histogram/grad_hist_pixel.h"
#include "simd/channels/table/channel_scalar.h"

namespace ubd::grad_hist_vector {
// Internal linkage: each ISA's file compiles its own copy with its own instruction set flags.
namespace {

constexpr int kBin = 4;
constexpr int kMaxOrients = 16;

// Orientation sources: angles, or acos table indices with the table.
struct Angles {
  const float* ori;
  template <class L>
  void load(std::ptrdiff_t offset, typename L::V out[4]) const {
    L::load_cells_transposed(ori + offset, out);
  }
  float at(std::ptrdiff_t offset) const { return ori[offset]; }
};

struct AcosIndices {
  const std::int32_t* index;
  const float* table;
  template <class L>
  void load(std::ptrdiff_t offset, typename L::V out[4]) const {
    L::lookup_cells_transposed(index + offset, table, out);
  }
  float at(std::ptrdiff_t offset) const { return table[index[offset]]; }
};

template <class L, int kFixed, class Source>
void hist_bin4(const float* mag, const Source& source, std::ptrdiff_t src_stride, int width, int height,
               int runtime_orients, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  using V = typename L::V;
  using I = typename L::I;
  const int n = kFixed > 0 ? kFixed : runtime_orients;
  const grad_hist_pixel::Quantiser q(n, kBin);
  const int cells_w = width / kBin, cells_h = height / kBin;
  const V vscale = L::splat(q.orient_scale), vnorm = L::splat(q.norm);
  const I last_bin = L::splat_int(n - 1);
  for (int cy = 0; cy < cells_h; ++cy) {
    int cx = 0;
    for (; cx + L::kLanes <= cells_w; cx += L::kLanes) {
      V acc[kMaxOrients];
      for (int k = 0; k < n; ++k) acc[k] = L::zero();
      for (int y = cy * kBin; y < (cy + 1) * kBin; ++y) {
        const std::ptrdiff_t offset = y * src_stride + cx * kBin;
        V m4[4], o4[4];
        L::load_cells_transposed(mag + offset, m4);
        source.template load<L>(offset, o4);
        for (int j = 0; j < 4; ++j) {
          const V o = L::mul(o4[j], vscale);
          I b0 = L::truncate(o);
          const V frac = L::sub(o, L::to_float(b0));
          b0 = L::zero_above(b0, last_bin);  // b0 >= n -> 0
          const V m = L::mul(m4[j], vnorm);
          const V m1 = L::mul(frac, m);
          const V m0 = L::sub(m, m1);
          // b1 = b0 + 1 wrapped, so "b1 == k" is "b0 == k - 1 (mod n)": one comparison per
          // bin serves both. Bin k gets m0 where b0 == k, else m1 where b1 == k, else +0.
          auto in0_previous = L::equal(b0, last_bin);
          for (int k = 0; k < n; ++k) {
            const auto in0 = L::equal(b0, L::splat_int(k));
            acc[k] = L::add(acc[k], L::bin_value(in0, m0, in0_previous, m1));
            in0_previous = in0;
          }
        }
      }
      for (int k = 0; k < n; ++k) L::store(hist + k * hist_channel_stride + cy * hist_stride + cx, acc[k]);
    }
    // Remaining cells: one at a time, same order.
    for (; cx < cells_w; ++cx) {
      float* cell = hist + cy * hist_stride + cx;
      for (int k = 0; k < n; ++k) cell[k * hist_channel_stride] = 0;
      for (int y = cy * kBin; y < (cy + 1) * kBin; ++y)
        for (int x = cx * kBin; x < (cx + 1) * kBin; ++x) {
          const std::ptrdiff_t i = y * src_stride + x;
          q.add(source.at(i), mag[i], cell, hist_channel_stride);
        }
    }
  }
}

// True when the vector path takes these parameters.
inline bool vector_path(int bin, int orient_count) {
  return bin == kBin && orient_count >= 2 && orient_count <= kMaxOrients;
}

template <class L, class Source>
void hist(const float* mag, const Source& source, std::ptrdiff_t src_stride, int width, int height, int orient_count,
          float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  if (orient_count == 6)  // the engine's (and the toolbox's) default
    hist_bin4<L, 6>(mag, source, src_stride, width, height, 6, hist, hist_stride, hist_channel_stride);
  else hist_bin4<L, 0>(mag, source, src_stride, width, height, orient_count, hist, hist_stride, hist_channel_stride);
}

template <class L>
void grad_hist(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
               int orient_count, float* hist_out, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride) {
  if (!vector_path(bin, orient_count)) {
    scalar::grad_hist(mag, ori, src_stride, width, height, bin, orient_count, hist_out, hist_stride,
                      hist_channel_stride);
    return;
  }
  hist<L>(mag, Angles{ori}, src_stride, width, height, orient_count, hist_out, hist_stride, hist_channel_stride);
}

template <class L>
void grad_hist_acos_index(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                          int height, int bin, int orient_count, float* hist_out, std::ptrdiff_t hist_stride,
                          std::size_t hist_channel_stride) {
  if (!vector_path(bin, orient_count)) {
    scalar::grad_hist_acos_index(mag, acos_index, src_stride, width, height, bin, orient_count, hist_out, hist_stride,
                                 hist_channel_stride);
    return;
  }
  hist<L>(mag, AcosIndices{acos_index, grad_acos_table()}, src_stride, width, height, orient_count, hist_out,
          hist_stride, hist_channel_stride);
}

}  // namespace
}  // namespace ubd::grad_hist_vector
