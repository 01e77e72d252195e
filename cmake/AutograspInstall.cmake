# `make install` / `cmake --install`: the module libraries (installed by
# autograsp_module, cmake/AutograspModule.cmake) as the CMake package
# autograsp, the run-time data and the CLI (apps/CMakeLists.txt). docs/api.md.
include(CMakePackageConfigHelpers)

install(EXPORT autograsp-targets
        NAMESPACE autograsp::
        FILE autograsp-targets.cmake
        DESTINATION ${AUTOGRASP_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/autograspConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/autograspConfig.cmake
  INSTALL_DESTINATION ${AUTOGRASP_INSTALL_CMAKEDIR}
  PATH_VARS AUTOGRASP_INSTALL_DATADIR)
# 0.x: a minor version may change the API.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/package/autograspConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/autograspConfig.cmake
              ${PROJECT_BINARY_DIR}/package/autograspConfigVersion.cmake
        DESTINATION ${AUTOGRASP_INSTALL_CMAKEDIR})

# What the libraries and the CLI read at run time (autograsp::DataRoot()):
# robot packages, scenes and object meshes, task trees, calibrations, the
# orientation CNN's weights and the planning problem set (5 MB in all).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/tasks ${PROJECT_SOURCE_DIR}/data
        DESTINATION ${AUTOGRASP_INSTALL_DATADIR})

# The test install.examples: installs this build into a scratch prefix
# (build/install-test/prefix) and builds and runs examples/ against it alone.
# Not in the sanitizer and fuzz builds: the examples would have to be built
# with the same instrumentation and Eigen allocator setting
# (EIGEN_MALLOC_ALREADY_ALIGNED), which are this build tree's flags and not part
# of the installed package's interface, and the trial under ASan would take
# minutes; the libraries' code is run under ASan by their own tests there.
if(AUTOGRASP_BUILD_TESTS AND NOT AUTOGRASP_SANITIZE AND NOT AUTOGRASP_BUILD_FUZZ)
  add_test(NAME install.examples
           COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND} CXX=${CMAKE_CXX_COMPILER}
                   ${PROJECT_SOURCE_DIR}/scripts/test-install.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/install-test)
  # It builds with two jobs.
  set_tests_properties(install.examples PROPERTIES LABELS install PROCESSORS 2)
endif()
