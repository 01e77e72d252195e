# libFuzzer harnesses for every parser autograsp owns (docs/design.md convention 12).
# Build with clang: `make fuzz` (configures build-fuzz with AUTOGRASP_BUILD_FUZZ=ON).
# Without AUTOGRASP_BUILD_FUZZ (the test builds, any compiler) each harness is
# built as <name>_replay instead, and a test replays its corpus (fuzz/corpus/<name>:
# seed inputs and past crashes).
# Harnesses may read models/ from the source tree.
add_compile_definitions(${AUTOGRASP_SOURCE_DIR_DEFINITION})
function(autograsp_fuzzer name)
  if(AUTOGRASP_BUILD_FUZZ)
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    add_executable(${name}_replay ${name}.cc replay_main.cc)
    target_link_libraries(${name}_replay PRIVATE ${ARGN})
    add_test(NAME ${name}_corpus COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz_corpus)
  endif()
endfunction()

autograsp_fuzzer(task_xml_fuzz autograsp::task)
autograsp_fuzzer(mjcf_fuzz autograsp::robot)
autograsp_fuzzer(urdf_fuzz autograsp::robot)
autograsp_fuzzer(object_library_fuzz autograsp::world)
autograsp_fuzzer(calibration_yaml_fuzz autograsp::perception_camera)
autograsp_fuzzer(scene_config_fuzz autograsp::sim)
autograsp_fuzzer(obj_mesh_fuzz autograsp::perception_contour)
autograsp_fuzzer(robot_description_fuzz autograsp::robot)
autograsp_fuzzer(eval_report_fuzz autograsp::eval)
autograsp_fuzzer(orientation_dataset_fuzz autograsp::learning ${OpenCV_LIBS})
