# The stereo contour detector of paper 000: CNS image, mesh contours and their
# edge look-up table, contour responses, local and global search, tracker.
#
# The AVX2 kernels (*_simd.cc, and the AVX2 blocks of cns_response.cc) exist only
# on x86-64: elsewhere the *_simd.cc files are left out, AUTOGRASP_X86_SIMD is 0,
# CnsHaveAvx2() is false and the scalar kernels run (simd_internal.h).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_autograsp_x86_simd 1)
  set(_autograsp_simd_sources "")
else()
  set(_autograsp_x86_simd 0)
  set(_autograsp_simd_sources cns_image_simd.cc mesh_contour_simd.cc)
endif()
autograsp_module(NAME perception_contour DEPS autograsp::perception_camera
                 TEST_DEPS ${OpenCV_LIBS}
                 EXCLUDE_SOURCES ${_autograsp_simd_sources})
target_compile_definitions(autograsp_perception_contour PRIVATE
                           AUTOGRASP_X86_SIMD=${_autograsp_x86_simd})
if(TARGET autograsp_perception_contour_test)
  # The kernel tests include the *_internal.h headers, which need the same value.
  target_compile_definitions(autograsp_perception_contour_test
                             PRIVATE AUTOGRASP_X86_SIMD=${_autograsp_x86_simd})
endif()
