// The AVX-512 block sums: simd/channels/aggregate/aggregate_vector.h bound to the AVX-512
// lanes, 16 cells at a time, the row tail as one vector of masked loads and a masked store.
//
// The cells come in the order of an in-lane 4 x 4 transpose: element 4L + i of out[j] is
// float j of cell 4i + L (128-bit lane L of load k holds cell 4k + L). In-lane shuffles only
// (8 per 16 cells, against 8 two-source cross-lane permutes for the natural order); the sums
// are per lane, so one permute per output vector restores the order (cells_in_order).
#include "simd/lanes/fp_contract_off_avx2.h"  // first: the same rule as the AVX2 files (see there)

#include "simd/channels/aggregate/aggregate_vector.h"
#include "simd/channels/table/channel_kernels_avx512.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

struct AggregateLanes : Lanes {
  template <bool kAllCells>
  static void load_lane_transposed(const float* p, int cells, V out[4]) {
    V a[4];
    for (int k = 0; k < 4; ++k) {
      if (kAllCells) {
        a[k] = _mm512_loadu_ps(p + 16 * k);
      } else {
        const int floats = cells * 4 - 16 * k;
        a[k] = floats >= 16 ? _mm512_loadu_ps(p + 16 * k) : floats <= 0 ? zero() : load_first(p + 16 * k, floats);
      }
    }
    const V t0 = _mm512_unpacklo_ps(a[0], a[1]), t1 = _mm512_unpackhi_ps(a[0], a[1]);
    const V t2 = _mm512_unpacklo_ps(a[2], a[3]), t3 = _mm512_unpackhi_ps(a[2], a[3]);
    out[0] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    out[1] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
    out[2] = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
    out[3] = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  }
  static void load_cells(const float* p, V out[4]) { load_lane_transposed<true>(p, 16, out); }
  static void load_first_cells(const float* p, int cells, V out[4]) { load_lane_transposed<false>(p, cells, out); }
  // Cell c = 4i + L is element 4L + i of the lane-transposed vectors.
  static V cells_in_order(V v) {
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15), v);
  }
};

}  // namespace

void aggregate(const float* src, std::ptrdiff_t src_stride, int cells_w, int cells_h, int shrink,
               float multiplier, float* dst, std::ptrdiff_t dst_stride) {
  aggregate_vector::aggregate<AggregateLanes>(src, src_stride, cells_w, cells_h, shrink, multiplier, dst,
                                              dst_stride);
}

}  // namespace ubd::avx512
