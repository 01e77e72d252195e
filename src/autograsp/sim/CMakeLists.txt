# The world. Only sim/ (with its scenarios/) and eval/ may include these headers or link this target.

# Debian 12's libmujoco-dev exports /usr/include/libqhull_r/ as an include
# directory of mujoco::mujoco without depending on libqhull-dev, and CMake
# refuses a missing include path. MuJoCo's public headers do not need qhull.
get_target_property(_autograsp_mujoco_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_autograsp_mujoco_inc_ok "")
foreach(_dir IN LISTS _autograsp_mujoco_inc)
  if(EXISTS "${_dir}")
    list(APPEND _autograsp_mujoco_inc_ok "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES
                      INTERFACE_INCLUDE_DIRECTORIES "${_autograsp_mujoco_inc_ok}")

autograsp_module(NAME sim DEPS autograsp::robot autograsp::world
                 PRIVATE_DEPS mujoco::mujoco PkgConfig::OSMESA PkgConfig::TINYXML2
                              nlohmann_json::nlohmann_json
                 TEST_DEPS ${OpenCV_LIBS})

# The scenario generators (scenarios/): the worlds the evals and data sets are
# drawn from, a module of their own inside sim/.
add_subdirectory(scenarios)
