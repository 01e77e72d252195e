autograsp_module(NAME control DEPS autograsp::robot autograsp::planning)
