# Perception, one module per folder; dependencies point one way:
#   camera <- stereo <- color <- learned;  camera <- contour
# OpenCV and libtorch stay private: public headers take plain image structs.
add_subdirectory(camera)
add_subdirectory(stereo)
add_subdirectory(color)
add_subdirectory(contour)
add_subdirectory(learned)
