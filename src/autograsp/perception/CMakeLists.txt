# OpenCV and libtorch stay private: public headers take plain image structs.
autograsp_module(NAME perception DEPS autograsp::robot PRIVATE_DEPS ${OpenCV_LIBS} ${TORCH_LIBRARIES})
