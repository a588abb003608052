// AVX-512 packed soft cascades (depth 2, 3, 4): the schedule of simd/cascade/cascade_vector.h with 16 windows per
// vector for the first trees and the list, 8 (the AVX2 binding) for the last trees. Lane
// masks are opmask registers, strided and listed windows native gathers, and the list is
// compacted with vpcompressd / vcompressps into a register, stored whole (the list has 16
// entries of slack; the compress-to-memory form measured the same on AMD Zen 5).
// Same additions per window as the scalar twin. Measured faster than AVX2 on Zen 5 (cascade
// + NMS on peds30 about 5% less), so the AVX-512 table has its own entry.
#include "simd/lanes/intrinsics_avx512.h"  // first: see there

#include "simd/cascade/cascade_lanes_avx2.h"
#include "simd/cascade/cascade_vector.h"
#include "simd/lanes/lanes_avx512.h"

namespace ubd::avx512 {
namespace {

struct CascadeLanes : Lanes {
  // Survivors past the list stage are few and spatially clustered: 16 adjacent windows run
  // mostly dead lanes (with a 16-lane last stage the cascade was ~10% slower than AVX2).
  using Last = avx2::CascadeLanes;
  // Gathers, as on AVX2: the list pays off only once few windows are left (test640x480:
  // 1/8 best, 1/4 and 1/16 2-5% slower), and a listed window loads only the child it goes to.
  static constexpr int kListRarity = 8;
  static constexpr bool kGatherChild = true;

  static M all() { return static_cast<M>(0xFFFF); }
  static I lane() { return _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15); }
  static M first_lanes(int n) { return _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(n), lane()); }
  static int bits(M m) { return static_cast<int>(_cvtmask16_u32(m)); }
  static M from_bits(int mask) { return _cvtu32_mask16(static_cast<unsigned>(mask)); }
  static I iota(int start) { return _mm512_add_epi32(_mm512_set1_epi32(start), lane()); }
  static I strided(int start, int step, int used) {
    return _mm512_add_epi32(_mm512_set1_epi32(start),
                            _mm512_maskz_mullo_epi32(first_lanes(used), lane(), _mm512_set1_epi32(step)));
  }
  static I load_offsets(const std::int32_t* p) { return _mm512_loadu_si512(p); }
  static I listed_offsets(const std::int32_t* p, M valid) { return _mm512_maskz_loadu_epi32(valid, p); }
  static V gather(const float* base, I offsets) { return _mm512_i32gather_ps(offsets, base, 4); }
  static I add_unless(I offsets, M m, int delta) {
    return _mm512_mask_add_epi32(offsets, _knot_mask16(m), offsets, _mm512_set1_epi32(delta));
  }
  // Dead lanes are zero after the compress: offset 0, window (0, 0) of the grid.
  static int append_live(cascade_batch::SurvivorList<kLanes>& list, int at, M live, I offset, V score, I index) {
    _mm512_storeu_si512(list.offset + at, _mm512_maskz_compress_epi32(live, offset));
    _mm512_storeu_ps(list.score + at, _mm512_maskz_compress_ps(live, score));
    _mm512_storeu_si512(list.index + at, _mm512_maskz_compress_epi32(live, index));
    return at + __builtin_popcount(_cvtmask16_u32(live));
  }
};

}  // namespace

UBD_CASCADE_PACKED_ENTRIES(CascadeLanes)

}  // namespace ubd::avx512
