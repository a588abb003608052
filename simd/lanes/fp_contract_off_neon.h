// Included FIRST by every NEON channel kernel file: turns off the compiler's contraction
// of a * b + c into one fused multiply-add for the rest of the file.
//
// Why: GCC's default in C++ (even with -std=c++17) is -ffp-contract=fast, and it applies to
// intrinsics too (vmulq_f32 / vaddq_f32 are plain vector operators in its headers), so on
// AArch64 it would fuse them into fmla. These kernels follow the scalar source order,
// unfused. (On ARMv7 with -mfpu=neon the only multiply-accumulate, vmla, rounds the
// product first, so it is harmless there.) The scalar reference is unfused as well
// (simd/lanes/exact_float.h), so the two agree bit for bit. Clang gets its own pragma.
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
