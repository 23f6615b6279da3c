# Google Benchmark programs (not tests): run them by hand, e.g.
#   taskset -c 1 build/bench/bench_core --benchmark_min_time=1
#
# saferpath_add_benchmark(<name> SOURCES ... [LINK ...] [INCLUDE ...] [DEPENDS <plugin targets>])
function(saferpath_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK;INCLUDE;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE saferpath::core benchmark::benchmark saferpath_warnings ${ARG_LINK})
  target_include_directories(${name} PRIVATE ${ARG_INCLUDE})
  target_compile_definitions(${name} PRIVATE
    SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
endfunction()

# Core: ground projection, pipeline overhead with the minimal plugins.
saferpath_add_benchmark(bench_core SOURCES core_bench.cpp)

# MPC tracker: one solve per back end, through the registry.
saferpath_add_benchmark(bench_mpc SOURCES mpc_bench.cpp DEPENDS saferpath_tracker_mpc)

# TSM mapper: its stages compiled in directly, and the plugin through the registry.
set(_tsm ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm)
saferpath_add_benchmark(bench_tsm
  SOURCES tsm_bench.cpp ${_tsm}/free_space_classifier.cpp ${_tsm}/free_space_refinement.cpp
          ${_tsm}/signed_score.cpp ${_tsm}/tsm_score_field.cpp ${_tsm}/tsm_parameters.cpp
  LINK opencv_imgproc saferpath_tsm_score_lookup INCLUDE ${_tsm}
  DEPENDS saferpath_mapper_tsm saferpath_depth_sim_depth)

# Refiners on TSM fields of rendered scenes: MP-SVES settings and the Ipopt comparison.
saferpath_add_benchmark(bench_refiners SOURCES refiner_bench.cpp LINK opencv_imgproc
  DEPENDS saferpath_mapper_tsm saferpath_mapper_octomap saferpath_depth_sim_depth saferpath_refiner_mp_sves saferpath_refiner_ipopt)

# Simulator: rendering, clearance, physics step.
saferpath_add_benchmark(bench_sim SOURCES sim_bench.cpp LINK saferpath::sim)

# Closed loop: whole trials (render + pipeline + physics), simulated seconds per wall second.
saferpath_add_benchmark(bench_closed_loop SOURCES closed_loop_bench.cpp LINK saferpath::experiment
  DEPENDS saferpath_guidance_route saferpath_mapper_tsm saferpath_depth_sim_depth saferpath_refiner_mp_sves
          saferpath_supervisor_emergency_indicator saferpath_tracker_mpc saferpath_tracker_pd)

# Learned models: per-forward time of each ONNX graph (1 thread and all threads), NoMaD's whole
# step, and `sample_choice: safest` against `first` on synthetic obstacle fields.
saferpath_add_benchmark(bench_models
  SOURCES models_bench.cpp ${PROJECT_SOURCE_DIR}/plugins/guidance/nomad/nomad_model.cpp
          ${PROJECT_SOURCE_DIR}/plugins/guidance/nomad/ddpm.cpp
  LINK saferpath_models_common INCLUDE ${PROJECT_SOURCE_DIR}/plugins/guidance/nomad)

# The `octomap` mapper: memory updates per frame, the whole plugin, fused look-ups.
saferpath_add_benchmark(bench_octomap SOURCES octomap_bench.cpp LINK saferpath_octomap_memory
  DEPENDS saferpath_mapper_octomap saferpath_mapper_tsm saferpath_depth_sim_depth)

# A whole deployed NoMaD frame (Depth-Anything-V2 + NoMaD + TSM + MP-SVES + Emergency Indicator)
# on each inference back end, sequential and with the concurrent mapper (full-size graphs).
saferpath_add_benchmark(bench_deployed_frame SOURCES deployed_frame_bench.cpp
  DEPENDS saferpath_guidance_nomad saferpath_mapper_tsm saferpath_depth_depth_anything_v2 saferpath_refiner_mp_sves
          saferpath_supervisor_emergency_indicator saferpath_tracker_mpc)

# saferpath_ros end to end on a real rosmaster: image arrival to the first command (ROS builds).
if(SAFERPATH_ROS_FOUND)
  saferpath_add_benchmark(bench_ros_latency SOURCES ros_latency_bench.cpp ${PROJECT_SOURCE_DIR}/tests/ros/ros_processes.cpp
    LINK saferpath_ros_support opencv_imgcodecs opencv_imgproc DEPENDS saferpath_ros saferpath_plugins)
  target_compile_definitions(bench_ros_latency PRIVATE SAFERPATH_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endif()
