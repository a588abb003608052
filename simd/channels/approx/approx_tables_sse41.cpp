// Tables behind simd/channels/approx/approx_sse41.h (the shared mantissa tables of
// simd/channels/approx/approx_mantissa_tables.h) and the check of the hardware rcpps / rsqrtps against them.
#include "simd/lanes/fp_contract_off.h"  // first: see there

#include <atomic>

#include "simd/channels/approx/approx_mantissa_tables.h"
#include "simd/channels/approx/approx_sse41.h"
#include "simd/channels/approx/approx_control_sse41.h"

namespace ubd::sse41 {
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
  const __m128i lanes = _mm_mullo_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(step));
  const __m128i bits = _mm_or_si128(
      _mm_set1_epi32(exponent << 23),
      _mm_and_si128(_mm_add_epi32(_mm_set1_epi32(mantissa), lanes), _mm_set1_epi32(0x7fffff)));
  const __m128 x = _mm_castsi128_ps(bits);
  const Approx hardware{gather.rcp, gather.rsqrt, true};
  const __m128 a = rsqrt ? reference_rsqrt4(x, hardware) : reference_rcp4(x, hardware);
  const __m128 b = rsqrt ? reference_rsqrt4(x, gather) : reference_rcp4(x, gather);
  const __m128i diff = _mm_xor_si128(_mm_castps_si128(a), _mm_castps_si128(b));
  return _mm_testz_si128(diff, diff) != 0;
}

// Hardware result bits for the 4 inputs with the given exponent and mantissas m .. m + 3,
// against one expected value (they share their top 12 mantissa bits when m % 4 == 0).
bool all_equal(__m128 hardware, std::int32_t expected) {
  const __m128i diff = _mm_xor_si128(_mm_castps_si128(hardware), _mm_set1_epi32(expected));
  return _mm_testz_si128(diff, diff) != 0;
}

// Every mantissa at exponents 127 and 128 (both rsqrt parities; the expected value is the
// table entry itself, adjusted by the exponent), and at every exponent of the fast paths
// ([1, 252] rcp, [1, 254] rsqrt) a sample of 2^13 mantissas whose odd stride walks
// through all the low bits. A few ms, once.
bool check_hardware() {
  const ApproxTables& t = tables();
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  for (std::int32_t m = 0; m < (1 << 23); m += 4) {
    const std::int32_t k = m >> 11;
    const __m128 x127 = _mm_castsi128_ps(_mm_add_epi32(_mm_set1_epi32((127 << 23) | m), lanes));
    const __m128 x128 = _mm_castsi128_ps(_mm_add_epi32(_mm_set1_epi32((128 << 23) | m), lanes));
    if (!all_equal(_mm_rcp_ps(x127), t.rcp[k]) || !all_equal(_mm_rcp_ps(x128), t.rcp[k] - (1 << 23)) ||
        !all_equal(_mm_rsqrt_ps(x127), t.rsqrt[k]) || !all_equal(_mm_rsqrt_ps(x128), t.rsqrt[4096 + k]))
      return false;
  }
  const Approx gather{t.rcp, t.rsqrt, false};
  constexpr std::int32_t kStride = 1021;
  for (int exponent = 1; exponent <= 254; ++exponent)
    for (std::int32_t m = exponent; m < (1 << 13) * kStride; m += 4 * kStride) {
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

}  // namespace ubd::sse41
