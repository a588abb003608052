// SSE4.1 packed soft cascades (depth 2, 3, 4): the schedule of simd/cascade/cascade_vector.h with 4 windows per
// vector. Without a gather instruction, listed and strided windows are loaded lane by lane;
// the list is compacted with a byte shuffle per vector. Same additions per window as the
// scalar twin.
#include <smmintrin.h>

#include "simd/cascade/cascade_vector.h"
#include "simd/lanes/lanes_sse41.h"

namespace ubd::sse41 {
namespace {

// For each 4-bit mask of live lanes, the pshufb control that packs their 32-bit lanes to the
// front (the rest repeat lane 0, so every offset stored is one of the vector's windows).
struct CompressTable {
  alignas(16) std::uint8_t bytes[16][16];
};
constexpr CompressTable make_compress_table() {
  CompressTable table{};
  for (int mask = 0; mask < 16; ++mask) {
    int packed = 0;
    for (int lane = 0; lane < 4; ++lane) {
      if (!(mask & (1 << lane))) continue;
      for (int b = 0; b < 4; ++b) table.bytes[mask][4 * packed + b] = static_cast<std::uint8_t>(4 * lane + b);
      ++packed;
    }
    for (; packed < 4; ++packed)
      for (int b = 0; b < 4; ++b) table.bytes[mask][4 * packed + b] = static_cast<std::uint8_t>(b);
  }
  return table;
}
constexpr CompressTable kCompress = make_compress_table();

struct CascadeLanes : Lanes {
  using Last = CascadeLanes;
  // Listed lanes cost a scalar load each (peds30: 1/4 best; 1/8 was 10% slower on AcfInria),
  // so they load all three nodes rather than select a child first.
  static constexpr int kListRarity = 4;
  static constexpr bool kGatherChild = false;

  static M all() { return _mm_castsi128_ps(_mm_set1_epi32(-1)); }
  static M first_lanes(int n) {
    return _mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(n), _mm_setr_epi32(0, 1, 2, 3)));
  }
  static int bits(M m) { return _mm_movemask_ps(m); }
  static M from_bits(int mask) {
    const __m128i lane_bits = _mm_setr_epi32(1, 2, 4, 8);
    return _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(mask), lane_bits), lane_bits));
  }
  static I iota(int start) { return _mm_add_epi32(_mm_set1_epi32(start), _mm_setr_epi32(0, 1, 2, 3)); }
  static I strided(int start, int step, int used) {
    return _mm_setr_epi32(start, used > 1 ? start + step : start, used > 2 ? start + 2 * step : start,
                          used > 3 ? start + 3 * step : start);
  }
  static I load_offsets(const std::int32_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
  static I listed_offsets(const std::int32_t* p, M valid) {
    return _mm_and_si128(load_offsets(p), _mm_castps_si128(valid));
  }
  static V gather(const float* base, I o) {
    return _mm_setr_ps(base[_mm_cvtsi128_si32(o)], base[_mm_extract_epi32(o, 1)], base[_mm_extract_epi32(o, 2)],
                       base[_mm_extract_epi32(o, 3)]);
  }
  static int append_live(cascade_batch::SurvivorList<kLanes>& list, int at, M live, I offset, V score, I index) {
    const int mask = _mm_movemask_ps(live);
    const __m128i order = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.bytes[mask]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(list.offset + at), _mm_shuffle_epi8(offset, order));
    _mm_storeu_ps(list.score + at, _mm_castsi128_ps(_mm_shuffle_epi8(_mm_castps_si128(score), order)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(list.index + at), _mm_shuffle_epi8(index, order));
    // The live count from a nibble table: without -mpopcnt, __builtin_popcount is a libgcc call.
    return at + static_cast<int>((0x4332322132212110ull >> (4 * mask)) & 0xF);
  }
};

}  // namespace

UBD_CASCADE_PACKED_ENTRIES(CascadeLanes)

}  // namespace ubd::sse41
