# Cameras: chessboard stereo calibration and rectification, board pose (PnP),
# hand-eye calibration, calibration files, the OpenCV image helpers the other
# perception modules use (image_internal.h, calibration_internal.h) and its threads.
# The test of triangulation with a recovered calibration needs stereo/.
autograsp_module(NAME perception_camera DEPS autograsp::robot PRIVATE_DEPS ${OpenCV_LIBS}
                 TEST_DEPS autograsp::perception_stereo)
