# OpenCV stays private: public headers take plain image structs.
autograsp_module(NAME perception DEPS autograsp::robot PRIVATE_DEPS ${OpenCV_LIBS})
