// Channel-feature kernels (DESIGN.md section 2): colour conversion, triangle smoothing,
// gradients, orientation histograms, LBP, block aggregation, resampling.
//
// One table of function pointers per ISA (and arithmetic); channel_kernels() returns the table of
// active_isa(), channel_kernels_for(isa) a given one (the scalar table when that ISA has no
// channel kernels compiled in). The scalar kernels (simd/channels/*/*_scalar.cpp,
// declared in simd/channels/table/channel_scalar.h) are the specification; every other table is tested against
// them (tests/unit/channels_kernels_test.cpp and the SIMD equality tests).
//
// Conventions shared by every kernel:
//  - planes are row-major float arrays; `*_stride` arguments count elements (floats for
//    float planes, bytes for uint8 images) from one row to the next, and are >= the width;
//  - width and height are >= 1 unless stated; nothing is allocated, all memory is the
//    caller's (scratch sizes are given by the *_scratch_floats() helpers below);
//  - outputs never alias inputs unless the kernel says so.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd/arithmetic.h"
#include "simd/isa.h"

namespace ubd {

// Where R, G and B sit inside one pixel of an interleaved 8-bit image. A grey image is
// bytes_per_pixel = 1 with r = g = b = 0 (it is then treated as R = G = B).
struct PixelLayout {
  int bytes_per_pixel = 3;
  int r = 0, g = 1, b = 2;
};

// Separable resampling weights along one axis (the toolbox's imResampleMex coefficients):
// output sample d is sum over taps t in [begin[d], begin[d+1]) of weight[t] * in[index[t]].
// Shrinking averages the covered input area (weights sum to 1), enlarging interpolates
// linearly between pixel centres, clamped at the borders. Built by build_resample_axis().
struct ResampleAxis {
  int src_len = 0;
  int dst_len = 0;
  const int* begin = nullptr;  // dst_len + 1 offsets into index / weight
  const int* index = nullptr;  // input sample of each tap, in [0, src_len)
  const float* weight = nullptr;
};

struct ChannelKernels {
  // Interleaved uint8 pixels -> L, U, V planes (DESIGN.md section 2; cube-root LUT of
  // luv_cube_root_table(), indexed (int)(Y * 1024); 1/(X + 15Y + 3Z) with reference_rcp, or
  // correctly rounded in the portable table, in the reference's SSE operation order: see
  // simd/channels/color/luv_scalar.cpp). src_stride in bytes.
  void (*luv)(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height, float* l,
              float* u, float* v, std::ptrdiff_t dst_stride);
  // Interleaved uint8 pixels -> grey in [0,1]: (.2989360213 R + .5870430745 G + .1140209043 B) / 255
  // (the toolbox's rgbConvert 'gray'); grey input is just divided by 255.
  void (*gray)(const std::uint8_t* src, std::ptrdiff_t src_stride, PixelLayout layout, int width, int height,
               float* dst, std::ptrdiff_t dst_stride);
  // Triangle filter of integer radius r >= 1 (kernel 1 2 .. r+1 .. 2 1, normalised), first
  // along rows then along columns, symmetric borders (x[-1] = x[0], x[-2] = x[1], ...,
  // reflected again for planes smaller than the kernel). scratch: conv_tri_scratch_floats().
  // dst may equal src (in place). An empty plane (width or height 0) writes nothing.
  void (*conv_tri)(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride, int width,
                   int height, int radius, float* scratch);
  // Gradient magnitude and orientation of a stack of `plane_count` planes (gradMag of the
  // toolbox): Gx, Gy central differences / 2 inside, one-sided at the borders; each pixel
  // takes the plane with the largest Gx^2 + Gy^2 (first plane wins ties). As the toolbox,
  // with q = min(reference_rsqrt(Gx^2 + Gy^2), 1e10): mag = reference_rcp(q) and the
  // orientation in [0, pi) is grad_acos_table()[(int)(Gx * q * 10000) with the sign of Gy
  // xor-ed in]. `ori` may be null (magnitude only). A flat pixel gets mag 1e-10 and
  // orientation pi/2. Portable table: mag = max(sqrt(Gx^2 + Gy^2), 1e-10) and the index
  // (int)((Gx * 10000) / mag), both correctly rounded (simd/channels/gradient/grad_mag_scalar.cpp).
  void (*grad_mag)(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int height,
                   float* mag, float* ori, std::ptrdiff_t dst_stride);
  // grad_mag of a band of `rows` rows starting at `planes` (and at mag / ori), told whether
  // the row before its first row (row_above) and the row after its last (row_below) are
  // valid input: where they are, Gy takes central differences instead of the one-sided
  // border rule, so a band equals the same rows of the whole-plane grad_mag bit for bit and
  // a strip can be computed without halo rows (simd/channels/gradient/grad_mag_rows.h). grad_mag(..., height,
  // ...) is grad_mag_band(..., height, false, false, ...).
  void (*grad_mag_band)(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width, int rows,
                        bool row_above, bool row_below, float* mag, float* ori, std::ptrdiff_t dst_stride);
  // grad_mag_band that leaves each pixel's acos table index (the orientation is
  // grad_acos_table()[acos_index]) instead of the angle, for grad_hist_acos_index: the table
  // lookups then happen inside the histogram kernel, which saves a pass over the
  // orientation plane (grad_mag's angle lookups after each row are ~30% of its time).
  // acos_index must not be null.
  void (*grad_mag_band_acos_index)(const float* const* planes, int plane_count, std::ptrdiff_t src_stride, int width,
                                   int rows, bool row_above, bool row_below, float* mag, std::int32_t* acos_index,
                                   std::ptrdiff_t dst_stride);
  // mag = mag * reference_rcp(smooth + norm_const), element-wise, in place; portable table:
  // mag = mag / (smooth + norm_const).
  void (*grad_mag_norm)(float* mag, const float* smooth, std::ptrdiff_t stride, int width, int height,
                        float norm_const);
  // Orientation histogram aggregated over bin x bin cells (gradHist, softBin = 0): each
  // pixel's mag / bin^2 is split linearly between the two nearest of `orient_count` bins
  // over [0, pi) (bin k centred at k*pi/orient_count, wrapping). Output: (height/bin) rows x
  // (width/bin) cells x orient_count planes; pixels beyond the last whole cell are ignored.
  // The kernel overwrites (zeroes first) the output.
  void (*grad_hist)(const float* mag, const float* ori, std::ptrdiff_t src_stride, int width, int height, int bin,
                    int orient_count, float* hist, std::ptrdiff_t hist_stride, std::size_t hist_channel_stride);
  // grad_hist with the orientation given as acos table indices (grad_mag_band_acos_index):
  // the same output as grad_hist with ori[x] = grad_acos_table()[acos_index[x]], bit for bit.
  void (*grad_hist_acos_index)(const float* mag, const std::int32_t* acos_index, std::ptrdiff_t src_stride, int width,
                               int height, int bin, int orient_count, float* hist, std::ptrdiff_t hist_stride,
                               std::size_t hist_channel_stride);
  // Rotation-invariant uniform LBP (P=8, R=1) of a grey plane, code/9 in [0,1]: the exact
  // definition (neighbours, comparison, borders) is in simd/channels/lbp/lbp_scalar.cpp.
  void (*lbp)(const float* gray, std::ptrdiff_t src_stride, int width, int height, float* dst,
              std::ptrdiff_t dst_stride);
  // dst cell (cy, cx) = multiplier * sum of the shrink x shrink block of src at
  // (cy*shrink, cx*shrink), for cells_w x cells_h cells (src holds at least cells*shrink).
  void (*aggregate)(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink, float multiplier,
                    float* dst, std::ptrdiff_t dst_stride);
  // dst = ratio * resample(src): first along rows with `x` (src rows of x.src_len ->
  // x.dst_len), then along columns with `y`. scratch: resample_scratch_floats().
  void (*resample)(const float* src, std::ptrdiff_t src_stride, float* dst, std::ptrdiff_t dst_stride,
                   const ResampleAxis& x, const ResampleAxis& y, float ratio, float* scratch);
  // data *= factor (the pyramid's power-law correction when no resampling is needed).
  void (*multiply)(float* data, std::ptrdiff_t stride, int width, int height, float factor);
  // One approximated pyramid level: each of `planes` planes resampled and post-smoothed,
  // dst[p] = conv_tri(ratio[p] * resample(src[p]), radius), bit for bit what
  //   resample(src[p], src_stride, dst[p], dst_stride, x, y, ratio[p], resample_scratch);
  //   conv_tri(dst[p], dst_stride, dst[p], dst_stride, x.dst_len, y.dst_len, radius, smooth_scratch);
  // gives (the scalar table's entry is that composition; so is any ISA's without a fused
  // form, and any radius a fused form does not take), with the one exception of the AVX
  // conv_tri kernels: the fused forms also compute a + 2b as one FMA, which differs only
  // where 2b overflows (|b| >= 2^127). The planes share the axes, so a vector kernel plans
  // its row pass once per call, not once per plane, and smooths each resampled vector as it
  // is made, in registers (simd/resample/resample_smooth_vector.h). No dst plane may overlap a src
  // plane (the fused forms detect it and run the composition, which gives the scalar
  // in-place result). resample_scratch: resample_scratch_floats(x, y);
  // smooth_scratch: conv_tri_scratch_floats(x.dst_len, y.dst_len) (for the composition).
  void (*resample_smooth)(const float* const* src, std::ptrdiff_t src_stride, float* const* dst,
                          std::ptrdiff_t dst_stride, int planes, const ResampleAxis& x, const ResampleAxis& y,
                          const float* ratio, int radius, float* resample_scratch, float* smooth_scratch);
};

// Two tables per ISA, one per arithmetic (simd/arithmetic.h): they differ only in luv, the
// grad_mag entries and grad_mag_norm. The reference table's entries are specified by
// scalar::luv, scalar::grad_mag, ..., the portable table's by scalar::portable::luv, ...
const ChannelKernels& channel_kernels(Arithmetic arithmetic);  // active_isa()'s
// `isa`'s table for `arithmetic` (the scalar one when that ISA has no channel kernels).
const ChannelKernels& channel_kernels_for(Isa isa, Arithmetic arithmetic);
// The reference arithmetic's table of `isa` (what the scalar specification functions outside
// scalar::portable name).
const ChannelKernels& channel_kernels_for(Isa isa);
// One-time set-up of every available ISA's kernels (the x86 kernels build rcp/rsqrt tables
// and check rcpps/rsqrtps against them: 5-80 ms; the vector LBP kernels' pattern table). Idempotent, no heap;
// ChannelComputer::init calls it so that the cost never lands in the first frame.
void prepare_channel_kernels();

// ---- Shared constants, tables and set-up helpers (not per ISA) ----

// Entries of the L lookup table: 1025 values for Y in [0,1] in steps of 1/1024, padded with
// the last value so that (int)(Y * 1024) may overshoot a little.
constexpr int kLuvTableSize = 1064;
// L / 270 for Y = i / 1024 (the toolbox's lTable).
const float* luv_cube_root_table();

// The toolbox's acos table: grad_acos_table()[i] = acos(i / 10000) for i in [-10000, 10000),
// pi (clamped to pi - 1e-6) below, 0 above; valid indices [-kAcosTableSpan, kAcosTableSpan).
// The orientation of (gx, gy) is table[(int)(gx / |g| * 10000 * sign(gy))] (truncation).
constexpr int kAcosTableSteps = 10000;
constexpr int kAcosTableSpan = 10010;
const float* grad_acos_table();  // points at the entry for 0

// The reference's approximate 1/x and 1/sqrt(x) (its _mm_rcp_ps / _mm_rsqrt_ps, reproduced
// bit for bit from tables, see simd/channels/approx/reference_approx.cpp). Used by luv (1/(X+15Y+3Z)),
// grad_mag (1/|G| and |G|) and grad_mag_norm (1/(S+c)), so that our channels match the
// golden outputs; a vector kernel must produce the same values (a table gather, or the
// hardware instruction where it has been checked to agree with the tables).
float reference_rcp(float x);
float reference_rsqrt(float x);

// The size helpers below are defined in simd/channels/table/channel_kernels.cpp, not inline here: this header is
// included by files built with ISA flags, and an inline function's copy from such a file may
// be the one the linker keeps for every caller.
// Scratch floats conv_tri needs for a width x height plane.
std::size_t conv_tri_scratch_floats(int width, int height);
// Taps one ResampleAxis may hold (capacity of its index / weight arrays).
std::size_t resample_axis_capacity(int src_len, int dst_len);
// Fills begin (dst_len + 1 entries), index and weight (resample_axis_capacity() entries)
// with the coefficients for resampling src_len samples to dst_len, and points `out` at them.
void build_resample_axis(int src_len, int dst_len, int* begin, int* index, float* weight, ResampleAxis* out);
// Scratch floats resample() needs: the row-resampled intermediate (src rows x dst columns).
std::size_t resample_scratch_floats(const ResampleAxis& x, const ResampleAxis& y);

}  // namespace ubd
