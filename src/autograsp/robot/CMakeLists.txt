# The robot's own description (kinematic tree read from its model file), FK,
# Jacobians, IK, gravity; and the hardware interfaces (robot_interface.h), the only bridge to the world.
autograsp_module(NAME robot DEPS autograsp::math PRIVATE_DEPS PkgConfig::TINYXML2 PkgConfig::NLOPT
                 nlohmann_json::nlohmann_json)
