# Google Benchmark programs (not tests): run them by hand, e.g.
#   build/bench/bench_core --benchmark_min_time=1
add_executable(bench_core core_bench.cpp)
target_link_libraries(bench_core PRIVATE saferpath::core benchmark::benchmark saferpath_warnings)
target_compile_definitions(bench_core PRIVATE
  SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
