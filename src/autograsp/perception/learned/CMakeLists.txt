# The orientation CNN of paper 002, Sec. 3.3 (inference): the only target
# that links libtorch.
autograsp_module(NAME perception_learned DEPS autograsp::perception_color
                 PRIVATE_DEPS ${OpenCV_LIBS} ${TORCH_LIBRARIES})
