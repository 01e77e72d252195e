# The `autograsp` command line: main registers the subcommands, one file each (commands.h).
file(GLOB autograsp_app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(autograsp ${autograsp_app_srcs})
target_include_directories(autograsp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(autograsp PRIVATE autograsp::eval autograsp::learning CLI11::CLI11
                      nlohmann_json::nlohmann_json)
install(TARGETS autograsp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
