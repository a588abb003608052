// The permute plan of simd/resample/resample_permute_plan.h for AVX2's 8 lanes, built 8 outputs at a
// time with gathers: the same plan (tests/unit/resample_kernels_test.cpp) as
// ubd::plan_resample_permute(x, 8, plan), the specification, in about a third of its time
// (it is built on every resample call). The AVX-512 twin: simd/resample/resample_plan_avx512.h.
#pragma once

#include "simd/channel_kernels.h"
#include "simd/resample/resample_permute_plan.h"

namespace ubd::avx2 {

bool plan_resample_permute(const ResampleAxis& x, ResamplePermutePlan* plan);

}  // namespace ubd::avx2
