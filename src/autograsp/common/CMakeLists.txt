autograsp_module(NAME common DEPS Eigen3::Eigen PRIVATE_DEPS spdlog::spdlog)
# DataRoot's candidates (data_root.h): this source tree, and where `make
# install` puts models/, tasks/ and data/. Only data_root.cc sees them.
set_source_files_properties(data_root.cc PROPERTIES COMPILE_DEFINITIONS
  "AUTOGRASP_DATA_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";AUTOGRASP_DATA_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/autograsp\"")
