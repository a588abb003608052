#include "simd/isa.h"

#include <cstring>
#include <initializer_list>

#include "platform/cpu_features.h"

namespace ubd {
namespace {
Isa g_active = best_isa();
}  // namespace

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::Scalar: return "scalar";
    case Isa::Sse41: return "sse41";
    case Isa::Avx2: return "avx2";
    case Isa::Neon: return "neon";
  }
  return "unknown";
}

bool isa_available(Isa isa) {
  const CpuFeatures& f = cpu_features();
  switch (isa) {
    case Isa::Scalar: return true;
#ifdef UBD_HAVE_SSE41
    case Isa::Sse41: return f.sse41;
#endif
#ifdef UBD_HAVE_AVX2
    case Isa::Avx2: return f.avx2;
#endif
#ifdef UBD_HAVE_NEON
    case Isa::Neon: return f.neon;
#endif
    default: return false;
  }
}

Isa best_isa() {
  for (Isa isa : {Isa::Avx2, Isa::Sse41, Isa::Neon})
    if (isa_available(isa)) return isa;
  return Isa::Scalar;
}

Isa active_isa() { return g_active; }

bool force_isa(Isa isa) {
  if (!isa_available(isa)) return false;
  g_active = isa;
  return true;
}

bool parse_isa(const char* name, Isa* out) {
  for (Isa isa : {Isa::Scalar, Isa::Sse41, Isa::Avx2, Isa::Neon}) {
    if (std::strcmp(name, isa_name(isa)) == 0) {
      *out = isa;
      return true;
    }
  }
  return false;
}

}  // namespace ubd
