// Included first by every scalar channel kernel: no fused multiply-add contraction.
//
// The scalar kernels are the specification and reproduce the reference's float arithmetic
// operation by operation; a compiler that fuses a*b + c (GCC and clang do by default on
// aarch64/armhf) changes the last bits, and through the reference's 12-bit reciprocal
// tables those become visible errors (up to 2e-3 in the histogram channels). So
// contraction is switched off for these translation units, whatever the build flags.
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
