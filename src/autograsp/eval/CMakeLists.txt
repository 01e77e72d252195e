autograsp_module(NAME eval DEPS autograsp::task autograsp::sim
                 PRIVATE_DEPS nlohmann_json::nlohmann_json ${OpenCV_LIBS})
