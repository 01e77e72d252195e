autograsp_module(NAME world DEPS autograsp::math PRIVATE_DEPS nlohmann_json::nlohmann_json)
