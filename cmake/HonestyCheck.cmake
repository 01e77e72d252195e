# The honesty rule as two tests (docs/design.md): cmake/honesty_probe.cc, which
# includes a sim/ header, is compiled once against an autonomy target and once
# against autograsp::sim. Neither target is part of a normal build
# (EXCLUDE_FROM_ALL); the tests build them. The first test passes only if the
# compiler reports that header as not found; the second, a control, passes only
# if the same file compiles where the header is visible, so that the first
# cannot pass for another reason (a broken probe, a missing file).
set(_autograsp_probe ${PROJECT_SOURCE_DIR}/cmake/honesty_probe.cc)

add_library(autograsp_honesty_probe_autonomy OBJECT EXCLUDE_FROM_ALL ${_autograsp_probe})
target_link_libraries(autograsp_honesty_probe_autonomy PRIVATE autograsp::task)

add_library(autograsp_honesty_probe_sim OBJECT EXCLUDE_FROM_ALL ${_autograsp_probe})
target_link_libraries(autograsp_honesty_probe_sim PRIVATE autograsp::sim)

# GCC: "honesty_probe.cc:5:10: fatal error: autograsp/sim/sim_world.h: No such
# file or directory"; clang: "... fatal error: 'autograsp/sim/sim_world.h' file
# not found".
set(_autograsp_not_found
    "honesty_probe\\.cc:[0-9]+:[0-9]+: fatal error: ('autograsp/sim/sim_world\\.h' file not found|autograsp/sim/sim_world\\.h: No such file or directory)")

add_test(NAME honesty.autonomy_cannot_include_sim
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
                 --target autograsp_honesty_probe_autonomy)
add_test(NAME honesty.sim_can_include_sim
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR}
                 --target autograsp_honesty_probe_sim)
# Both run the build tool in this build tree: one at a time.
set_tests_properties(honesty.autonomy_cannot_include_sim PROPERTIES
                     PASS_REGULAR_EXPRESSION "${_autograsp_not_found}"
                     RESOURCE_LOCK autograsp_build_tree LABELS honesty)
set_tests_properties(honesty.sim_can_include_sim PROPERTIES
                     RESOURCE_LOCK autograsp_build_tree LABELS honesty)
