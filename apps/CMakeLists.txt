add_executable(autograsp autograsp_main.cc)
target_link_libraries(autograsp PRIVATE autograsp::eval CLI11::CLI11 nlohmann_json::nlohmann_json)
