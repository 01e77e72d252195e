# libFuzzer harnesses for every parser autograsp owns (docs/design.md convention 12).
# Build with clang: `make fuzz` (configures build-fuzz with AUTOGRASP_BUILD_FUZZ=ON).
function(autograsp_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

autograsp_fuzzer(task_xml_fuzz autograsp::task)
autograsp_fuzzer(mjcf_fuzz autograsp::robot)
autograsp_fuzzer(urdf_fuzz autograsp::robot)
autograsp_fuzzer(object_library_fuzz autograsp::world)
autograsp_fuzzer(calibration_yaml_fuzz autograsp::perception_camera)
autograsp_fuzzer(scene_config_fuzz autograsp::sim)
autograsp_fuzzer(obj_mesh_fuzz autograsp::perception_contour)
autograsp_fuzzer(robot_description_fuzz autograsp::robot)
