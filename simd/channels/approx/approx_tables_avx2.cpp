// Tables behind simd/channels/approx/approx_avx2.h (the shared mantissa tables of
// simd/channels/approx/approx_mantissa_tables.h) and the check of the hardware rcpps / rsqrtps against them.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <atomic>

#include "simd/channels/approx/approx_mantissa_tables.h"
#include "simd/channels/approx/approx_avx2.h"
#include "simd/channels/approx/approx_control_avx2.h"

namespace ubd::avx2 {
namespace {

// The shared tables (simd/channels/approx/approx_mantissa_tables.h), as the signed lanes the gathers take.
struct ApproxTables {
  const std::int32_t* rcp;
  const std::int32_t* rsqrt;
};

const ApproxTables& tables() {
  static const ApproxTables t{reinterpret_cast<const std::int32_t*>(reference_rcp_mantissa_bits()),
                              reinterpret_cast<const std::int32_t*>(reference_rsqrt_mantissa_bits())};
  return t;
}

// Hardware vs table path on 8 inputs with the given exponent and mantissas m .. m + 7*step.
bool agrees(int exponent, std::int32_t mantissa, std::int32_t step, const Approx& gather, bool rsqrt) {
  const __m256i lanes = _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(step));
  const __m256i bits = _mm256_or_si256(
      _mm256_set1_epi32(exponent << 23),
      _mm256_and_si256(_mm256_add_epi32(_mm256_set1_epi32(mantissa), lanes), _mm256_set1_epi32(0x7fffff)));
  const __m256 x = _mm256_castsi256_ps(bits);
  const Approx hardware{gather.rcp, gather.rsqrt, true};
  const __m256 a = rsqrt ? reference_rsqrt8(x, hardware) : reference_rcp8(x, hardware);
  const __m256 b = rsqrt ? reference_rsqrt8(x, gather) : reference_rcp8(x, gather);
  const __m256i diff = _mm256_xor_si256(_mm256_castps_si256(a), _mm256_castps_si256(b));
  return _mm256_testz_si256(diff, diff) != 0;
}

// Hardware result bits for the 8 inputs with the given exponent and mantissas m .. m + 7,
// against one expected value (they share their top 12 mantissa bits when m % 8 == 0).
bool all_equal(__m256 hardware, std::int32_t expected) {
  const __m256i diff = _mm256_xor_si256(_mm256_castps_si256(hardware), _mm256_set1_epi32(expected));
  return _mm256_testz_si256(diff, diff) != 0;
}

// Every mantissa at exponents 127 and 128 (both rsqrt parities; the expected value is the
// table entry itself, adjusted by the exponent), and at every exponent of the fast paths
// ([1, 252] rcp, [1, 254] rsqrt) a sample of 2^13 mantissas whose odd stride walks
// through all the low bits. A few ms, once.
bool check_hardware() {
  const ApproxTables& t = tables();
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::int32_t m = 0; m < (1 << 23); m += 8) {
    const std::int32_t k = m >> 11;
    const __m256 x127 = _mm256_castsi256_ps(_mm256_add_epi32(_mm256_set1_epi32((127 << 23) | m), lanes));
    const __m256 x128 = _mm256_castsi256_ps(_mm256_add_epi32(_mm256_set1_epi32((128 << 23) | m), lanes));
    if (!all_equal(_mm256_rcp_ps(x127), t.rcp[k]) || !all_equal(_mm256_rcp_ps(x128), t.rcp[k] - (1 << 23)) ||
        !all_equal(_mm256_rsqrt_ps(x127), t.rsqrt[k]) || !all_equal(_mm256_rsqrt_ps(x128), t.rsqrt[4096 + k]))
      return false;
  }
  const Approx gather{t.rcp, t.rsqrt, false};
  constexpr std::int32_t kStride = 1021;
  for (int exponent = 1; exponent <= 254; ++exponent)
    for (std::int32_t m = exponent; m < (1 << 13) * kStride; m += 8 * kStride) {
      if (exponent <= 252 && !agrees(exponent, m, kStride, gather, false)) return false;
      if (!agrees(exponent, m, kStride, gather, true)) return false;
    }
  return true;
}

std::atomic<bool> g_allow_hardware{true};

}  // namespace

const std::int32_t* rcp_mantissa_table() { return tables().rcp; }
const std::int32_t* rsqrt_mantissa_table() { return tables().rsqrt; }

bool approx_hardware_agrees() {
  static const bool agrees = check_hardware();
  return agrees;
}

void allow_approx_hardware(bool allow) { g_allow_hardware.store(allow, std::memory_order_relaxed); }

Approx approx_state() {
  return Approx{tables().rcp, tables().rsqrt,
                g_allow_hardware.load(std::memory_order_relaxed) && approx_hardware_agrees()};
}

// Builds the tables and runs the instruction check now rather than inside the first frame.
void prepare_channel_approx() { (void)approx_state(); }

}  // namespace ubd::avx2
