add_executable(urabench_bench bench_main.cpp reference_bench.cpp queue_bench.cpp heuristic_bench.cpp planner_bench.cpp scaling_bench.cpp
               replanning_bench.cpp harness_bench.cpp per_problem_bench.cpp
               cold_query_bench.cpp)
target_link_libraries(urabench_bench PRIVATE urabench::planners urabench::replanning urabench::datasets urabench::harness
                      benchmark::benchmark
                      urabench::warnings)
# tests/support/lazy_queue.hpp: the textbook queue the queue benchmarks compare against (not a library queue).
target_include_directories(urabench_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The planner benchmarks read the committed problem files under datasets/problems/.
target_compile_definitions(urabench_bench PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# ompl-rrtstar and image reads go through modules (cmake/Modules.cmake).
add_dependencies(urabench_bench urabench_modules)
