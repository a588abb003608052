// The AVX2 lane binding of simd/cascade/cascade_vector.h: 8 windows per vector. Adjacent windows are
// one unaligned load per node (col_step == 1), strided and listed ones a hardware gather; the
// list is compacted with a permutation per vector. Included by cascade_packed_avx2.cpp and,
// for its last-tree stage, cascade_packed_avx512.cpp (internal linkage: each compiles its own
// copy with its own flags).
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "simd/cascade/cascade_batch.h"
#include "simd/lanes/lanes_avx2.h"

namespace ubd::avx2 {
namespace {

// For each 8-bit mask of live lanes, their lane numbers packed to the front, one per byte
// (the rest 0: lane 0, so every offset stored is one of the vector's windows).
struct CompressTable {
  std::uint64_t lanes[256];
};
constexpr CompressTable make_compress_table() {
  CompressTable table{};
  for (int mask = 0; mask < 256; ++mask) {
    int packed = 0;
    for (int lane = 0; lane < 8; ++lane)
      if (mask & (1 << lane)) table.lanes[mask] |= static_cast<std::uint64_t>(lane) << (8 * packed++);
  }
  return table;
}
constexpr CompressTable kCompress = make_compress_table();

struct CascadeLanes : Lanes {
  using Last = CascadeLanes;  // the last trees too run 8 adjacent windows per vector
  // A hardware gather costs about as much as 8 scalar loads here, so the list pays off only
  // once few windows are left (peds30: 1/2 was 10% slower on AcfInria, 1/16 on the trained
  // models), and a listed window loads only the child it goes to.
  static constexpr int kListRarity = 8;
  static constexpr bool kGatherChild = true;

  static M all() { return _mm256_castsi256_ps(_mm256_set1_epi32(-1)); }
  static I lane() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
  static M first_lanes(int n) { return _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(n), lane())); }
  static int bits(M m) { return _mm256_movemask_ps(m); }
  static M from_bits(int mask) {
    const __m256i lane_bits = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
    return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(mask), lane_bits), lane_bits));
  }
  static I iota(int start) { return _mm256_add_epi32(_mm256_set1_epi32(start), lane()); }
  static I strided(int start, int step, int used) {
    const __m256i steps = _mm256_mullo_epi32(lane(), _mm256_set1_epi32(step));
    return _mm256_add_epi32(_mm256_set1_epi32(start), _mm256_and_si256(steps, _mm256_castps_si256(first_lanes(used))));
  }
  static I load_offsets(const std::int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
  static I listed_offsets(const std::int32_t* p, M valid) {
    return _mm256_and_si256(load_offsets(p), _mm256_castps_si256(valid));
  }
  static V gather(const float* base, I offsets) { return _mm256_i32gather_ps(base, offsets, 4); }
  static I add_unless(I offsets, M m, int delta) {
    return _mm256_add_epi32(offsets, _mm256_andnot_si256(_mm256_castps_si256(m), _mm256_set1_epi32(delta)));
  }
  static int append_live(cascade_batch::SurvivorList<kLanes>& list, int at, M live, I offset, V score, I index) {
    const int mask = _mm256_movemask_ps(live);
    const __m256i order = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(static_cast<long long>(kCompress.lanes[mask])));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(list.offset + at), _mm256_permutevar8x32_epi32(offset, order));
    _mm256_storeu_ps(list.score + at, _mm256_permutevar8x32_ps(score, order));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(list.index + at), _mm256_permutevar8x32_epi32(index, order));
    return at + __builtin_popcount(static_cast<unsigned>(mask));
  }
};

}  // namespace
}  // namespace ubd::avx2
