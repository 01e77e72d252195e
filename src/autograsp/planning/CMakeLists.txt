# OMPL (Debian libompl-dev 1.5) is the baseline planner, private to
# ompl_planner.cc. Its config exports variables, not targets; it lists
# /usr/include among its include directories (which would reorder the system
# headers) and Boost libraries whose unversioned .so files only Boost's -dev
# packages install. libompl.so carries its own Boost dependencies, so its
# folder and the library itself are all that is used.
find_package(ompl REQUIRED)
find_library(AUTOGRASP_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(autograsp_ompl INTERFACE)
target_include_directories(autograsp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(autograsp_ompl INTERFACE ${AUTOGRASP_OMPL_LIBRARY})
# An installed package has no autograsp_ompl: its autograspConfig.cmake finds
# OMPL the same way and makes autograsp::ompl (cmake/autograspConfig.cmake.in).
autograsp_module(NAME planning DEPS autograsp::robot autograsp::collision
                 PRIVATE_DEPS $<BUILD_INTERFACE:autograsp_ompl>)
target_link_libraries(autograsp_planning INTERFACE $<INSTALL_INTERFACE:$<LINK_ONLY:autograsp::ompl>>)
