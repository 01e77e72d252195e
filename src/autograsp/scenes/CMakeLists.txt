# Scene generators at the edge beside sim/: the worlds the evals and data sets
# are drawn from (mug clutter, orientation samples, chessboard views, the
# simulated camera's optics). They see ground truth, so only sim/, scenes/
# and eval/ may include them. The orientation data set test reads its images
# with the trainer's loader (learning/).
autograsp_module(NAME scenes DEPS autograsp::perception_contour autograsp::sim
                 PRIVATE_DEPS ${OpenCV_LIBS}
                 TEST_DEPS autograsp::learning)
