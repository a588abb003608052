#include "simd/isa.h"

#include <atomic>
#include <cstring>
#include <initializer_list>

#include "platform/cpu_features.h"

namespace ubd {
namespace {
// Initialised at the first call (the first kernel lookup or force_isa()), not during static
// initialisation, so lookups from other translation units' static initialisers are safe.
std::atomic<Isa>& active() {
  static std::atomic<Isa> isa{best_isa()};
  return isa;
}
}  // namespace

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::Scalar: return "scalar";
    case Isa::Sse41: return "sse41";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
    case Isa::Neon: return "neon";
  }
  return "unknown";
}

bool isa_available(Isa isa) {
  [[maybe_unused]] const CpuFeatures& f = cpu_features();  // unused when built without SIMD
  switch (isa) {
    case Isa::Scalar: return true;
#ifdef UBD_HAVE_SSE41
    case Isa::Sse41: return f.sse41;
#endif
#ifdef UBD_HAVE_AVX2
    case Isa::Avx2: return f.avx2;
#endif
#ifdef UBD_HAVE_AVX512
    case Isa::Avx512: return f.avx512;
#endif
#ifdef UBD_HAVE_NEON
    case Isa::Neon: return f.neon;
#endif
    default: return false;
  }
}

Isa best_isa() {
  for (Isa isa : {Isa::Avx512, Isa::Avx2, Isa::Sse41, Isa::Neon})
    if (isa_available(isa)) return isa;
  return Isa::Scalar;
}

Isa active_isa() { return active().load(std::memory_order_relaxed); }

bool force_isa(Isa isa) {
  if (!isa_available(isa)) return false;
  active().store(isa, std::memory_order_relaxed);
  return true;
}

bool parse_isa(const char* name, Isa* out) {
  for (Isa isa : kAllIsas) {
    if (std::strcmp(name, isa_name(isa)) == 0) {
      *out = isa;
      return true;
    }
  }
  return false;
}

}  // namespace ubd
