# Offline training of the learned models (the orientation CNN of paper 002,
# Sec. 3.3): only `autograsp train` and tests link it; the robot's runtime
# runs the trained weights through perception/learned.
autograsp_module(NAME learning DEPS autograsp::perception_learned
                 PRIVATE_DEPS ${OpenCV_LIBS} ${TORCH_LIBRARIES})
