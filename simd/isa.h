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

enum class Isa { Scalar = 0, Sse41 = 1, Avx2 = 2, Neon = 3 };

const char* isa_name(Isa isa);
// Compiled into this binary *and* supported by this CPU.
bool isa_available(Isa isa);
// The best available ISA (the default choice).
Isa best_isa();
// The ISA used by kernel lookups right now.
Isa active_isa();
// Force an ISA; returns false (and changes nothing) when it is not available.
// Not thread-safe against concurrent detection: call it at start-up.
bool force_isa(Isa isa);
// Parses "scalar", "sse41", "avx2", "neon" (as printed by isa_name); false if unknown.
bool parse_isa(const char* name, Isa* out);

}  // namespace ubd
