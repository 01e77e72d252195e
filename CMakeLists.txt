cmake_minimum_required(VERSION 3.22)
project(autograsp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(AUTOGRASP_WERROR "Treat warnings as errors" OFF)
option(AUTOGRASP_SANITIZE "Build with ASan + UBSan" OFF)
option(AUTOGRASP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AUTOGRASP_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(AUTOGRASP_BUILD_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)
if(AUTOGRASP_WERROR)
  add_compile_options(-Werror)
endif()
if(AUTOGRASP_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized is unreliable under ASan's instrumentation
  # (false positives inside Eigen's assignment); the other builds keep it.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own offset-pointer aligned allocator.
  # OMPL (built without ASan) allocates and frees Eigen storage with malloc
  # and free, and Eigen's template code is shared between it and this
  # program, so both must use one scheme: malloc's. ASan's malloc returns
  # 16-byte aligned memory, which Eigen asserts in these Debug builds.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(AUTOGRASP_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AUTOGRASP_BUILD_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(mujoco REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
# libtorch 1.13 (Debian libtorch-dev): the orientation CNN (perception/learned and
# learning, private).
find_package(Torch REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# NLopt (Debian libnlopt-dev): the SQP half of the IK race (robot/inverse_kinematics.cc).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
# tinygltf 2.7 (Debian libtinygltf-dev, header-only here): the replays' glTF
# scenes (sim/replay_gltf.cc implements it).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

if(AUTOGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The source root, for the tests, benchmarks and fuzz harnesses only (their
# targets add it): the libraries and the CLI find models/, tasks/ and data/
# through autograsp::DataRoot() (common/data_root.h), so that an installed
# package does not depend on the source tree.
set(AUTOGRASP_SOURCE_DIR_DEFINITION AUTOGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Install layout (`make install`, docs/api.md): headers in include/autograsp/,
# the static libraries and their CMake package in lib/, the data in
# share/autograsp/, the CLI in bin/.
include(GNUInstallDirs)
set(AUTOGRASP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/autograsp)
set(AUTOGRASP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/autograsp)

include(cmake/AutograspModule.cmake)

add_subdirectory(src/autograsp/common)
add_subdirectory(src/autograsp/math)
add_subdirectory(src/autograsp/robot)
add_subdirectory(src/autograsp/world)
add_subdirectory(src/autograsp/perception)
add_subdirectory(src/autograsp/collision)
add_subdirectory(src/autograsp/planning)
add_subdirectory(src/autograsp/control)
add_subdirectory(src/autograsp/task)
add_subdirectory(src/autograsp/sim)
add_subdirectory(src/autograsp/learning)
add_subdirectory(src/autograsp/eval)
add_subdirectory(apps)
include(cmake/AutograspInstall.cmake)
if(AUTOGRASP_BUILD_TESTS)
  include(cmake/HonestyCheck.cmake)
endif()
if(AUTOGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AUTOGRASP_BUILD_FUZZ OR AUTOGRASP_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
