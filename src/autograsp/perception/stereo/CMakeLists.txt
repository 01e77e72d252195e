# Stereo triangulation through the rectified pair (paper 002, eq. 5).
autograsp_module(NAME perception_stereo DEPS autograsp::perception_camera
                 PRIVATE_DEPS ${OpenCV_LIBS})
