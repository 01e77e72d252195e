# The orientation data set test reads its images with the trainer's loader.
autograsp_module(NAME eval DEPS autograsp::task autograsp::perception_contour autograsp::sim
                 PRIVATE_DEPS nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                 TEST_DEPS autograsp::learning)
