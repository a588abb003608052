// <immintrin.h> for the AVX-512 files (include it after simd/lanes/fp_contract_off.h).
//
// GCC 12 reports the deliberately undefined pass-through operands inside its own AVX-512
// intrinsics (_mm512_undefined_*, unused under an all-ones mask) as uninitialised: a false
// positive in the compiler's header, silenced for the files that include this one.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
