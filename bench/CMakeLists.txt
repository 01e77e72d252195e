# The benchmarks read models/ and data/ from the source tree.
add_compile_definitions(${AUTOGRASP_SOURCE_DIR_DEFINITION})
find_package(benchmark REQUIRED)
add_executable(autograsp-bench perceive_bench.cc planning_bench.cc cns_bench.cc mesh_bench.cc cns_search_bench.cc
               collision_bench.cc reach_astar_bench.cc reach_map_bench.cc)
target_link_libraries(autograsp-bench PRIVATE autograsp::eval autograsp::collision ${OpenCV_LIBS} benchmark::benchmark
                      benchmark::benchmark_main)
