// Instruction-set selection for every kernel table in simd/.
//
// The ISA is chosen once, at the first kernel lookup (the first active_isa() call, even from a
// static initialiser), from the CPU features (best available), or forced by the caller
// (tests and benchmarks compare every ISA against Isa::Scalar).
// Each kernel family (channels, cascade, linear algebra) has its own table header and
// returns the table for active_isa(); a family that has no kernels for an ISA falls back
// to the scalar reference.
#pragma once

namespace ubd {

enum class Isa { Scalar = 0, Sse41 = 1, Avx2 = 2, Neon = 3, Avx512 = 4 };

// Every ISA (tests and benchmarks loop over these and skip the unavailable ones), and the
// vector ones only.
inline constexpr Isa kAllIsas[] = {Isa::Scalar, Isa::Sse41, Isa::Avx2, Isa::Avx512, Isa::Neon};
inline constexpr Isa kVectorIsas[] = {Isa::Sse41, Isa::Avx2, Isa::Avx512, Isa::Neon};

const char* isa_name(Isa isa);
// Compiled into this binary *and* supported by this CPU.
bool isa_available(Isa isa);
// The best available ISA (the default choice): AVX-512, AVX2, SSE4.1, NEON, scalar. AVX-512
// was measured faster only on AMD Zen 5 (full-width 512-bit units); on Intel cores that lower
// their clock for 512-bit code, benchmark it against --isa avx2 before relying on the default.
Isa best_isa();
// The ISA used by kernel lookups right now.
Isa active_isa();
// Force an ISA; returns false (and changes nothing) when it is not available.
// Not thread-safe against concurrent detection: call it at start-up.
bool force_isa(Isa isa);
// Parses "scalar", "sse41", "avx2", "avx512", "neon" (as printed by isa_name); false if unknown.
bool parse_isa(const char* name, Isa* out);

// The per-ISA tables of one kernel family (null where the ISA's directory was not compiled)
// and the one lookup rule all families share: the table of `isa` when it is compiled in and
// this CPU has it, else the scalar reference (so no lookup can hand out an illegal instruction).
// A family without AVX-512 kernels gives its AVX2 table for Isa::Avx512 (AVX-512 implies AVX2).
template <typename Table>
struct IsaTables {
  // Initialise as {&scalar, UBD_IF_SSE41(&sse41), UBD_IF_AVX2(&avx2), UBD_IF_NEON(&neon)
  // [, UBD_IF_AVX512(&avx512)]}.
  const Table* scalar = nullptr;
  const Table* sse41 = nullptr;
  const Table* avx2 = nullptr;
  const Table* neon = nullptr;
  const Table* avx512 = nullptr;

  const Table& for_isa(Isa isa) const {
    const Table* t = nullptr;
    if (isa_available(isa)) {
      switch (isa) {
        case Isa::Sse41: t = sse41; break;
        case Isa::Avx2: t = avx2; break;
        case Isa::Avx512: t = avx512 != nullptr ? avx512 : avx2; break;
        case Isa::Neon: t = neon; break;
        case Isa::Scalar: break;
      }
    }
    return t != nullptr ? *t : *scalar;
  }
};

}  // namespace ubd

// `x` when that ISA's directory is compiled in (simd/CMakeLists.txt), else nullptr.
#ifdef UBD_HAVE_SSE41
#define UBD_IF_SSE41(x) x
#else
#define UBD_IF_SSE41(x) nullptr
#endif
#ifdef UBD_HAVE_AVX2
#define UBD_IF_AVX2(x) x
#else
#define UBD_IF_AVX2(x) nullptr
#endif
#ifdef UBD_HAVE_AVX512
#define UBD_IF_AVX512(x) x
#else
#define UBD_IF_AVX512(x) nullptr
#endif
#ifdef UBD_HAVE_NEON
#define UBD_IF_NEON(x) x
#else
#define UBD_IF_NEON(x) nullptr
#endif
