autograsp_module(NAME eval DEPS autograsp::task autograsp::perception_contour autograsp::sim_scenarios
                                autograsp::sim
                 PRIVATE_DEPS nlohmann_json::nlohmann_json ${OpenCV_LIBS})
