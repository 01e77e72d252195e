autograsp_module(NAME planning DEPS autograsp::robot)
