// The batch kernel for CPUs with AVX2 and FMA (compiled with -mavx2 -mfma,
// see CMakeLists.txt); CollisionChecker calls it only when the CPU has both.
#define AG_BATCH_NS avx2
#define AG_BATCH_ENTRY BatchKernelAvx2
#define AG_BATCH_LANES 8
#include "autograsp/collision/batch_kernel_internal.h"
