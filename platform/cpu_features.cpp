#include "platform/cpu_features.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif
#if defined(__arm__) && defined(__linux__)
#include <sys/auxv.h>
#endif

namespace ubd {
namespace {

CpuFeatures detect() {
  CpuFeatures f;
#if defined(__x86_64__) || defined(__i386__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid(1, &a, &b, &c, &d)) {
    f.sse41 = (c & bit_SSE4_1) != 0;
    f.fma = (c & bit_FMA) != 0;
    const bool osxsave = (c & bit_OSXSAVE) != 0;
    bool ymm_enabled = false, zmm_enabled = false;
    if (osxsave) {
      unsigned lo = 0, hi = 0;
      __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
      ymm_enabled = (lo & 0x6) == 0x6;    // the OS saves XMM and YMM state
      zmm_enabled = (lo & 0xe6) == 0xe6;  // ... and the opmask and ZMM state
    }
    if (ymm_enabled && __get_cpuid_count(7, 0, &a, &b, &c, &d)) {
      f.avx2 = (b & bit_AVX2) != 0 && f.fma;
      const unsigned avx512_bits = bit_AVX512F | bit_AVX512BW | bit_AVX512DQ | bit_AVX512VL;
      f.avx512 = zmm_enabled && f.avx2 && (b & avx512_bits) == avx512_bits;
    }
  }
#elif defined(__aarch64__)
  f.neon = true;  // Advanced SIMD is mandatory on AArch64.
#elif defined(__arm__) && defined(__linux__)
  constexpr unsigned long kHwcapNeon = 1ul << 12;  // HWCAP_NEON on 32-bit ARM Linux
  f.neon = (getauxval(AT_HWCAP) & kHwcapNeon) != 0;
#endif
  return f;
}

}  // namespace

const CpuFeatures& cpu_features() {
  static const CpuFeatures features = detect();
  return features;
}

}  // namespace ubd
