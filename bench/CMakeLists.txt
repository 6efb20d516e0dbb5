add_executable(urabench_bench bench_main.cpp heap_bench.cpp planner_bench.cpp replanning_bench.cpp)
target_link_libraries(urabench_bench PRIVATE urabench::planners urabench::replanning benchmark::benchmark urabench::warnings)
