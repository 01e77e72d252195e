#pragma once
/// Whether this build has the AVX2 kernels. src/autograsp/perception/CMakeLists.txt
/// defines AUTOGRASP_X86_SIMD for the perception library and its tests: 1 on
/// x86-64, where the *_simd.cc files are compiled and CnsHaveAvx2() asks the
/// CPU; 0 elsewhere, where only the scalar kernels exist and CnsHaveAvx2() is
/// false.
#ifndef AUTOGRASP_X86_SIMD
#error "AUTOGRASP_X86_SIMD (0 or 1) must come from the build: see src/autograsp/perception/CMakeLists.txt"
#endif
