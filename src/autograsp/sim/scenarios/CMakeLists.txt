# Scenario generators, part of the simulated world: the worlds the evals and
# data sets are drawn from (mug clutter, orientation samples, chessboard views,
# the simulated camera's optics). They place objects and cameras from ground
# truth, so they live in sim/ and only sim/ and eval/ may include them. The
# orientation data set test reads its images with the trainer's loader
# (learning/) and checks them with the moments estimator.
autograsp_module(NAME sim_scenarios DEPS autograsp::sim
                 PRIVATE_DEPS ${OpenCV_LIBS}
                 TEST_DEPS autograsp::learning)
