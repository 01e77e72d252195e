autograsp_module(NAME math DEPS autograsp::common Eigen3::Eigen)
