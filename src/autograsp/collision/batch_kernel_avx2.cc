// The batch kernel for CPUs with AVX2 and FMA; CollisionChecker calls it only
// when the CPU has both. Every header is included first, for the baseline
// target: only the kernel's own functions below the pragma get AVX2, so no
// inline function this file shares with others (the standard library's) is
// emitted here with instructions an older CPU lacks.
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "autograsp/collision/packed_scene_internal.h"

#pragma GCC push_options
#pragma GCC target("avx2,fma")
#define AG_BATCH_NS avx2
#define AG_BATCH_ENTRY BatchKernelAvx2
#define AG_BATCH_LANES 8
#include "autograsp/collision/batch_kernel_internal.h"
#pragma GCC pop_options
