# autograsp_module(NAME <name> [DEPS <targets...>] [PRIVATE_DEPS <targets...>]
#                  [TEST_DEPS <targets...>] [EXCLUDE_SOURCES <file names...>])
#
# One static library per module, built from every *.cc directly in the module
# folder (except EXCLUDE_SOURCES, names without the folder), plus one GoogleTest
# binary `autograsp_<name>_test` from test/*_test.cc. New files need no CMake
# edit (CONFIGURE_DEPENDS re-globs on build). A module folder may sit inside a
# folder of modules (perception/camera/, NAME perception_camera): its headers
# are autograsp/<folder below src/autograsp>/<file>.h.
#
# The honesty rule (docs/design.md): only sim/ (its scenarios/ included) and
# eval/ may include sim/ headers. The edge modules (AUTOGRASP_EDGE_MODULES) get src/ as their
# include root. Every other module, an autonomy module, gets
# AUTOGRASP_AUTONOMY_INCLUDE_DIR instead: a folder in the build tree holding
# autograsp/<folder> as a symbolic link to src/autograsp/<folder> for the
# autonomy modules only, so that a sim/ or eval/ header cannot be
# found from an autonomy target or its tests.
# A target that links sim, sim_scenarios or eval inherits src/ from it (apps/, bench/, fuzz/).
# An autonomy module's test that needs sim/ must say so: autograsp::sim in its
# TEST_DEPS, with the reason in a comment there (no test needs it today).
#
# Installed (cmake/AutograspInstall.cmake, docs/api.md): the library as
# autograsp::<name> in the export set autograsp-targets, and the module's
# headers (*.h directly in its folder, except *_internal.h) under
# include/autograsp/<folder>/. The installed package has one include root for
# every module: the honesty rule holds for this build tree only.
set(AUTOGRASP_EDGE_MODULES sim sim_scenarios eval)
set(AUTOGRASP_AUTONOMY_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include_autonomy)

function(autograsp_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PRIVATE_DEPS;TEST_DEPS;EXCLUDE_SOURCES" ${ARGN})
  set(target autograsp_${M_NAME})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src/autograsp ${CMAKE_CURRENT_SOURCE_DIR})
  if(M_NAME IN_LIST AUTOGRASP_EDGE_MODULES)
    set(include_root ${PROJECT_SOURCE_DIR}/src)
  else()
    set(include_root ${AUTOGRASP_AUTONOMY_INCLUDE_DIR})
    set(link ${include_root}/autograsp/${folder})
    get_filename_component(link_parent ${link} DIRECTORY)
    # In a build tree configured before a module folder became a folder of
    # modules, its parent is still a link into the sources: replace it by a
    # folder, or the new link would be made inside the source tree.
    if(IS_SYMLINK ${link_parent})
      file(REMOVE ${link_parent})
    endif()
    file(MAKE_DIRECTORY ${link_parent})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${link} SYMBOLIC)
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  foreach(name IN LISTS M_EXCLUDE_SOURCES)
    list(REMOVE_ITEM srcs ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  endforeach()
  if(NOT srcs)
    # A module with headers only so far.
    add_library(${target} INTERFACE)
    add_library(autograsp::${M_NAME} ALIAS ${target})
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${include_root}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  else()
    add_library(${target} STATIC ${srcs})
    add_library(autograsp::${M_NAME} ALIAS ${target})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${include_root}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${M_NAME})
  install(TARGETS ${target} EXPORT autograsp-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  list(FILTER headers EXCLUDE REGEX "_internal\\.h$")
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/autograsp/${folder})
  if(AUTOGRASP_BUILD_TESTS)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cc)
    if(tests)
      add_executable(${target}_test ${tests})
      target_link_libraries(${target}_test PRIVATE ${target} ${M_PRIVATE_DEPS} ${M_TEST_DEPS}
                            GTest::gtest GTest::gtest_main)
      target_compile_definitions(${target}_test PRIVATE ${AUTOGRASP_SOURCE_DIR_DEFINITION})
      gtest_discover_tests(${target}_test DISCOVERY_TIMEOUT 60
                           PROPERTIES LABELS ${M_NAME})
    endif()
  endif()
endfunction()
