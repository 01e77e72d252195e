// The batch kernel for any x86-64 CPU (SSE2, four lanes), the fallback of BatchKernelAvx2.
#define AG_BATCH_NS baseline
#define AG_BATCH_ENTRY BatchKernelBaseline
#define AG_BATCH_LANES 4
#include "autograsp/collision/batch_kernel_internal.h"
