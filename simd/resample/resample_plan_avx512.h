// The permute plan of simd/resample/resample_permute_plan.h for 16 lanes, built 16 outputs at a time
// with gathers: the same plan (bit for bit, tests/unit/resample_kernels_test.cpp) as
// ubd::plan_resample_permute(x, 16, plan), the specification. The AVX-512 resample builds
// it on every call, once per channel plane, where the scalar planner cost a fifth of the call.
#pragma once

#include "simd/channel_kernels.h"
#include "simd/resample/resample_permute_plan.h"

namespace ubd::avx512 {

bool plan_resample_permute(const ResampleAxis& x, ResamplePermutePlan* plan);

}  // namespace ubd::avx512
