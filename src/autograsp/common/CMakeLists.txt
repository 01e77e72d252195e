autograsp_module(NAME common DEPS Eigen3::Eigen PRIVATE_DEPS spdlog::spdlog)
