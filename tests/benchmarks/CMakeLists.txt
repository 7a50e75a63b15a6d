# Google Benchmark targets (BINPICK_BUILD_BENCHMARKS=ON). Timings live here,
# never in tests.
find_package(benchmark REQUIRED)
add_executable(plan_benchmark plan_benchmark.cpp)
target_link_libraries(plan_benchmark PRIVATE binpick::core binpick::synthetic benchmark::benchmark
                      binpick_warnings)

add_executable(sim_benchmark sim_benchmark.cpp)
target_link_libraries(sim_benchmark PRIVATE binpick::sim binpick::experiments binpick::synthetic benchmark::benchmark binpick_warnings)
