autograsp_module(NAME task DEPS autograsp::world autograsp::perception_camera autograsp::perception_color
                 autograsp::perception_learned autograsp::planning autograsp::control
                 PRIVATE_DEPS PkgConfig::TINYXML2 nlohmann_json::nlohmann_json)
