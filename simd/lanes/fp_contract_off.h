// Included FIRST by every kernel file, scalar and vector: no contraction of a * b + c into a
// fused multiply-add for the rest of the translation unit, whatever the build flags.
//
// Why: the scalar kernels are the specification and reproduce the reference's float
// arithmetic operation by operation; GCC's C++ default is -ffp-contract=fast (clang fuses by
// default on aarch64/armhf too), and it applies to intrinsics as well (_mm256_mul_ps /
// vmulq_f32 are plain vector operators in GCC's headers), so with -mfma on x86 or on AArch64
// it would fuse them (fmla, vfmadd). A fused kernel differs from the unfused specification in
// the last bit, and through the reference's 12-bit reciprocal tables such bits become
// visible errors (up to 2e-3 in the histogram channels). Every vector kernel follows the
// scalar source order unfused, so the two agree bit for bit. (ARMv7's vmla rounds the product
// first, so it is harmless there; SSE4.1 files have no FMA to fuse into, but stay exact should
// their flags ever grow one.) Clang gets its own pragma.
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
