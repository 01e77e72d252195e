# The world. Only sim/ and eval/ may include these headers or link this target.
autograsp_module(NAME sim DEPS autograsp::robot
                 PRIVATE_DEPS mujoco::mujoco PkgConfig::OSMESA PkgConfig::TINYXML2
                 TEST_DEPS ${OpenCV_LIBS})
