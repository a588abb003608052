// Included FIRST by every SSE4.1 channel kernel file: no contraction of a * b + c into a
// fused multiply-add for the rest of the file. These files are built with -msse4.1 only
// (no FMA), so GCC could not fuse anyway; the pragma keeps them exact should the flags
// ever grow an -mfma (GCC's C++ default is -ffp-contract=fast, and it applies to the
// intrinsics, which are plain vector operators in its headers). The scalar reference is
// unfused on every target (simd/lanes/exact_float.h).
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
