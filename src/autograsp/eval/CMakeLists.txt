autograsp_module(NAME eval DEPS autograsp::task autograsp::perception_contour autograsp::sim_scenarios
                                autograsp::sim
                 PRIVATE_DEPS nlohmann_json::nlohmann_json ${OpenCV_LIBS})

# The replay page (web/replay): its npm packages installed offline-capable from
# the lock file (npm ci) into the build tree, the viewer bundled with three.js
# by esbuild into the page template, and the template compiled into this
# library (eval/replay_page.h), so that a recording needs no files at run time.
find_program(AUTOGRASP_NODE node REQUIRED)
find_program(AUTOGRASP_NPM npm REQUIRED)
set(_web_src ${PROJECT_SOURCE_DIR}/web/replay)
set(_web_bin ${CMAKE_BINARY_DIR}/web/replay)
file(MAKE_DIRECTORY ${_web_bin})
set(_web_sources ${_web_src}/build.mjs ${_web_src}/validate_gltf.mjs ${_web_src}/src/replay.js
                 ${_web_src}/src/replay.html)
add_custom_command(
  OUTPUT ${_web_bin}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${_web_src}/package.json ${_web_src}/package-lock.json ${_web_bin}
  COMMAND ${AUTOGRASP_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${_web_bin}
  DEPENDS ${_web_src}/package.json ${_web_src}/package-lock.json
  COMMENT "npm ci: three.js, esbuild and the glTF validator for the replay page")
add_custom_command(
  OUTPUT ${_web_bin}/replay_page.html
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${_web_src}/src ${_web_bin}/src
  COMMAND ${CMAKE_COMMAND} -E copy ${_web_src}/build.mjs ${_web_src}/validate_gltf.mjs ${_web_bin}
  COMMAND ${AUTOGRASP_NODE} ${_web_bin}/build.mjs ${_web_bin}/replay_page.html
  DEPENDS ${_web_bin}/node_modules/.package-lock.json ${_web_sources}
  COMMENT "esbuild: the replay page")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cc
  COMMAND ${CMAKE_COMMAND} -DIN=${_web_bin}/replay_page.html
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cc -DNAME=kReplayPageTemplate
          -DNAMESPACE=autograsp::eval::internal -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${_web_bin}/replay_page.html ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
target_sources(autograsp_eval PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cc)
if(TARGET autograsp_eval_test)
  target_compile_definitions(autograsp_eval_test PRIVATE AUTOGRASP_NODE="${AUTOGRASP_NODE}"
                             AUTOGRASP_GLTF_VALIDATOR="${_web_bin}/validate_gltf.mjs")
endif()
