# Google Benchmark programs (not tests): run them by hand, e.g.
#   build/bench/bench_core --benchmark_min_time=1
add_executable(bench_core core_bench.cpp)
target_link_libraries(bench_core PRIVATE saferpath::core benchmark::benchmark saferpath_warnings)
target_compile_definitions(bench_core PRIVATE
  SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# MPC tracker: one solve per back end, through the registry.
add_executable(bench_mpc mpc_bench.cpp)
target_link_libraries(bench_mpc PRIVATE saferpath::core benchmark::benchmark saferpath_warnings)
target_compile_definitions(bench_mpc PRIVATE
  SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
set_target_properties(bench_mpc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_mpc saferpath_tracker_mpc)

# TSM mapper: its stages compiled in directly, and the plugin through the registry.
add_executable(bench_tsm tsm_bench.cpp
  ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/free_space_classifier.cpp
  ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/free_space_refinement.cpp
  ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/signed_score.cpp
  ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/tsm_score_field.cpp)
target_link_libraries(bench_tsm PRIVATE saferpath::core benchmark::benchmark saferpath_warnings opencv_imgproc)
target_include_directories(bench_tsm PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm)
target_compile_definitions(bench_tsm PRIVATE
  SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
set_target_properties(bench_tsm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_tsm saferpath_mapper_tsm saferpath_depth_sim_depth)

# Refiners on TSM fields of rendered scenes: MP-SVES settings and the Ipopt comparison.
add_executable(bench_refiners refiner_bench.cpp)
target_link_libraries(bench_refiners PRIVATE saferpath::core benchmark::benchmark saferpath_warnings opencv_imgproc)
target_compile_definitions(bench_refiners PRIVATE
  SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
set_target_properties(bench_refiners PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(bench_refiners saferpath_mapper_tsm saferpath_depth_sim_depth saferpath_refiner_mp_sves saferpath_refiner_ipopt)

# Simulator: rendering, clearance, physics step.
add_executable(bench_sim sim_bench.cpp)
target_link_libraries(bench_sim PRIVATE saferpath::sim benchmark::benchmark saferpath_warnings)
set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
