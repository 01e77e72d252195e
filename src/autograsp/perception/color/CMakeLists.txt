# Colour: HSV blobs, box fit, the stereo box locator, orientation from moments
# and the orientation estimator interface.
autograsp_module(NAME perception_color DEPS autograsp::perception_camera
                 PRIVATE_DEPS autograsp::perception_stereo ${OpenCV_LIBS})
