// Included FIRST by every AVX2 channel kernel file: turns off the compiler's contraction
// of a * b + c into one fused multiply-add for the rest of the file.
//
// Why: GCC's default in C++ (even with -std=c++17) is -ffp-contract=fast, and it applies to
// intrinsics too (_mm256_mul_ps / _mm256_add_ps are plain vector operators in its headers),
// so with -mfma it fuses them. The scalar reference on x86-64 is built without FMA, hence
// unfused (simd/lanes/exact_float.h keeps it so on every target); a fused kernel would
// differ from it in the last bit. Clang gets its own pragma.
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
