# autograsp_module(NAME <name> [DEPS <targets...>] [PRIVATE_DEPS <targets...>])
#
# One static library per module, built from every *.cc directly in the module
# folder, plus one GoogleTest binary `autograsp_<name>_test` from test/*_test.cc.
# New files need no CMake edit (CONFIGURE_DEPENDS re-globs on build).
function(autograsp_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PRIVATE_DEPS;TEST_DEPS" ${ARGN})
  set(target autograsp_${M_NAME})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  if(NOT srcs)
    # A module with headers only so far.
    add_library(${target} INTERFACE)
    add_library(autograsp::${M_NAME} ALIAS ${target})
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  else()
    add_library(${target} STATIC ${srcs})
    add_library(autograsp::${M_NAME} ALIAS ${target})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${target} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  endif()
  if(AUTOGRASP_BUILD_TESTS)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cc)
    if(tests)
      add_executable(${target}_test ${tests})
      target_link_libraries(${target}_test PRIVATE ${target} ${M_PRIVATE_DEPS} ${M_TEST_DEPS}
                            GTest::gtest GTest::gtest_main)
      gtest_discover_tests(${target}_test DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${M_NAME})
    endif()
  endif()
endfunction()
