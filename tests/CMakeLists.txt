include(GoogleTest)

set(SAFERPATH_FIXTURE_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixtures)

# saferpath_add_test(<name> SOURCES ... [LABELS ...] [LINK ...])
# Label `core` marks the suites that scripts/test also runs under ASan + UBSan.
function(saferpath_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE saferpath::core GTest::gtest GTest::gtest_main saferpath_warnings ${ARG_LINK})
  target_compile_definitions(${name} PRIVATE
    SAFERPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SAFERPATH_BUILD_PLUGIN_DIR="${SAFERPATH_BUILD_PLUGIN_DIR}"
    SAFERPATH_FIXTURE_DIR="${SAFERPATH_FIXTURE_DIR}"
    SAFERPATH_CLI="$<TARGET_FILE:saferpath>")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60
                       ENVIRONMENT "SAFERPATH_PLUGIN_PATH=")
endfunction()

add_subdirectory(plugins/fixtures)

saferpath_add_test(core_tests LABELS core
  SOURCES core/geometry_test.cpp core/camera_model_test.cpp core/unicycle_test.cpp
          core/logger_test.cpp core/stage_timings_test.cpp core/random_test.cpp core/tube_test.cpp
          core/frame_overlay_test.cpp
  LINK opencv_calib3d opencv_imgproc)
saferpath_add_test(config_tests LABELS core
  SOURCES config/config_loader_test.cpp config/validation_test.cpp config/robot_config_test.cpp
          config/test_registry.cpp config/parameter_binding_test.cpp)
saferpath_add_test(plugin_tests LABELS core
  SOURCES plugins/plugin_loading_test.cpp plugins/minimal_plugins_test.cpp)
add_dependencies(plugin_tests saferpath_fixture_plugins)
saferpath_add_test(mpc_tracker_tests LABELS core
  SOURCES plugins/mpc_tracker_test.cpp ${PROJECT_SOURCE_DIR}/plugins/tracker/mpc/unicycle_shooting.cpp
          ${PROJECT_SOURCE_DIR}/plugins/tracker/mpc/reference_resampler.cpp)
add_dependencies(mpc_tracker_tests saferpath_tracker_mpc)
saferpath_add_test(pipeline_tests LABELS core
  SOURCES pipeline/pipeline_test.cpp)
saferpath_add_test(cli_tests LABELS core
  SOURCES cli/cli_test.cpp LINK saferpath::experiment)
add_dependencies(cli_tests saferpath saferpath_plugins)

# The generated configuration reference must match docs/configuration.md.
add_test(NAME docs.configuration_reference_is_current
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:saferpath> -DDOC=${PROJECT_SOURCE_DIR}/docs/configuration.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_configuration_reference.cmake)
set_tests_properties(docs.configuration_reference_is_current PROPERTIES LABELS docs ENVIRONMENT "SAFERPATH_PLUGIN_PATH=")

# Out-of-tree plugin project built against the installed SDK (not in sanitizer builds).
if(NOT SAFERPATH_SANITIZE)
  add_test(NAME install.out_of_tree_plugin
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/out_of_tree_plugin_test.sh
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumer)
  set_tests_properties(install.out_of_tree_plugin PROPERTIES LABELS install TIMEOUT 600 RUN_SERIAL ON)
endif()

# `saferpath slurm` on the one-node Slurm cluster scripts/test starts (skipped without one).
if(NOT SAFERPATH_SANITIZE)
  add_test(NAME slurm.end_to_end
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_end_to_end_test.sh $<TARGET_FILE:saferpath> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/slurm_end_to_end)
  set_tests_properties(slurm.end_to_end PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77
                       ENVIRONMENT "SAFERPATH_PLUGIN_PATH=")
endif()

# Refiners: MP-SVES (plugin through the registry, and its optimiser compiled in directly).
saferpath_add_test(mp_sves_tests LABELS core
  SOURCES plugins/mp_sves_test.cpp plugins/scaling_kernels_test.cpp plugins/lane_dispatch_test.cpp plugins/smoothed_score_field_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/refiner/mp_sves/sves_optimizer.cpp ${PROJECT_SOURCE_DIR}/plugins/refiner/mp_sves/sves_parameters.cpp
  LINK Eigen3::Eigen saferpath_refiner_common)
target_include_directories(mp_sves_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/refiner/mp_sves)
add_dependencies(mp_sves_tests saferpath_refiner_mp_sves)

# TSM mapper and sim_depth: plugins through the registry, TSM internals compiled in directly.
saferpath_add_test(tsm_tests LABELS core
  SOURCES plugins/tsm_test.cpp plugins/tsm_score_field_test.cpp plugins/sim_depth_test.cpp
          ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/free_space_classifier.cpp
          ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/free_space_refinement.cpp
          ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/signed_score.cpp
          ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/tsm_score_field.cpp
          ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm/tsm_parameters.cpp
  LINK opencv_imgproc saferpath_tsm_score_lookup)
target_include_directories(tsm_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mapper/tsm)
# The score memory around a per-frame mapper (its field compiled in directly).
saferpath_add_test(score_memory_tests LABELS core SOURCES plugins/score_memory_test.cpp
                   ${PROJECT_SOURCE_DIR}/plugins/mapper/score_memory/memory_score_field.cpp)
target_include_directories(score_memory_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mapper/score_memory)
add_dependencies(score_memory_tests saferpath_mapper_score_memory saferpath_mapper_none)
add_dependencies(tsm_tests saferpath_mapper_tsm saferpath_depth_sim_depth saferpath_depth_given_depth)

# Supervisors: the emergency indicator.
saferpath_add_test(emergency_indicator_tests LABELS core SOURCES plugins/emergency_indicator_test.cpp)
add_dependencies(emergency_indicator_tests saferpath_supervisor_emergency_indicator)

# Simulator: world, renderer, simulated robot, latency.
saferpath_add_test(sim_tests LABELS core SOURCES sim/world_test.cpp sim/camera_renderer_test.cpp sim/sim_robot_test.cpp sim/randomiser_test.cpp sim/latency_test.cpp sim/reachability_test.cpp LINK saferpath::sim opencv_calib3d)

# Refiners: the NLopt and Ipopt solvers of the same safety problem.
saferpath_add_test(solver_refiner_tests LABELS core SOURCES plugins/solver_refiners_test.cpp)
# The ipopt refiner's NLP compiled in directly: its derivatives against finite differences.
saferpath_add_test(safety_nlp_tests LABELS core
  SOURCES plugins/safety_nlp_test.cpp ${PROJECT_SOURCE_DIR}/plugins/refiner/ipopt/safety_nlp.cpp
          ${PROJECT_SOURCE_DIR}/plugins/refiner/ipopt/control_rollout.cpp
          ${PROJECT_SOURCE_DIR}/plugins/refiner/ipopt/ipopt_parameters.cpp
  LINK saferpath_refiner_common saferpath_ipopt_common)
target_include_directories(safety_nlp_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/refiner/ipopt)
add_dependencies(solver_refiner_tests saferpath_refiner_nlopt saferpath_refiner_ipopt saferpath_refiner_scaling_nlp)

# The experiment runner (closed-loop trials in the simulator, results folders).
saferpath_add_test(experiment_tests LABELS core SOURCES experiment/runner_test.cpp experiment/sweep_test.cpp experiment/shards_test.cpp experiment/goal_approach_test.cpp experiment/method_selection_test.cpp
  LINK saferpath::experiment nlohmann_json::nlohmann_json)
# Seeded mutations of the shipped configs: validation never crashes; what it accepts runs.
saferpath_add_test(config_mutation_tests LABELS core SOURCES config/mutation_test.cpp LINK saferpath::experiment opencv_core)
# The model tools: the training smoke test and the dataset/label known answers (Debian's
# Python with PyTorch, installed by scripts/install-deps).
add_test(NAME python.train_sim COMMAND /usr/bin/python3 -m unittest tests/python/test_train_sim.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.train_sim PROPERTIES LABELS python TIMEOUT 600
                     ENVIRONMENT "OMP_NUM_THREADS=2;OPENBLAS_NUM_THREADS=1;PYTHONDONTWRITEBYTECODE=1")
# Data for learned guidance: procedural worlds, recorded topomaps, training datasets.
saferpath_add_test(learning_data_tests LABELS core SOURCES experiment/learning_data_test.cpp LINK saferpath::experiment)
target_link_libraries(learning_data_tests PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs)
add_dependencies(learning_data_tests saferpath_guidance_route saferpath_guidance_gnm saferpath_mapper_none
                 saferpath_refiner_passthrough saferpath_supervisor_passthrough saferpath_tracker_mpc saferpath_tracker_pd)
# Forked worker processes, in a program of their own (fork copies only the calling thread).
saferpath_add_test(worker_process_tests LABELS core SOURCES experiment/worker_processes_test.cpp LINK saferpath::experiment)
target_include_directories(worker_process_tests PRIVATE ${PROJECT_SOURCE_DIR}/framework/experiment)
add_dependencies(worker_process_tests saferpath_plugins)
add_dependencies(experiment_tests saferpath_plugins)

# Guidance for simulated experiments: `route` (OMPL; its planner compiled in directly) and `explore`.
saferpath_add_test(guidance_tests LABELS core SOURCES plugins/route_guidance_test.cpp plugins/route_plan_cache_test.cpp plugins/explore_guidance_test.cpp ${PROJECT_SOURCE_DIR}/plugins/guidance/route/route_planner.cpp ${PROJECT_SOURCE_DIR}/plugins/guidance/route/plan_cache.cpp ${PROJECT_SOURCE_DIR}/plugins/guidance/route/route_parameters.cpp ${PROJECT_SOURCE_DIR}/plugins/guidance/route/ompl_log_router.cpp LINK saferpath::sim saferpath_ompl)
target_include_directories(guidance_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/guidance/route)
add_dependencies(guidance_tests saferpath_guidance_route saferpath_guidance_explore)

# Learned models (gnm, vint, nomad, depth_anything_v2): their shared code and internals compiled
# in directly, the plugins through the registry, against the committed xtiny fixtures.
find_package(nlohmann_json 3 REQUIRED)  # golden.json files
set(_nomad ${PROJECT_SOURCE_DIR}/plugins/guidance/nomad)
set(_dav2 ${PROJECT_SOURCE_DIR}/plugins/depth/depth_anything_v2)
saferpath_add_test(models_tests LABELS core
  SOURCES models/ddpm_test.cpp models/topomap_test.cpp models/preprocessing_test.cpp
          models/golden_networks_test.cpp models/model_plugins_test.cpp
          ${_nomad}/ddpm.cpp ${_nomad}/nomad_model.cpp
          ${_dav2}/network_input_size.cpp ${_dav2}/depth_anything_network.cpp
  LINK saferpath_models_common opencv_imgcodecs nlohmann_json::nlohmann_json)
target_include_directories(models_tests PRIVATE ${_nomad} ${_dav2})
add_dependencies(models_tests saferpath_guidance_gnm saferpath_guidance_vint saferpath_guidance_nomad
                 saferpath_depth_depth_anything_v2)
saferpath_add_test(octomap_mapper_tests LABELS core SOURCES plugins/octomap_mapper_test.cpp
                   LINK saferpath_octomap_memory)
target_include_directories(octomap_mapper_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mapper/octomap)
add_dependencies(octomap_mapper_tests saferpath_mapper_octomap saferpath_mapper_tsm saferpath_mapper_none
                 saferpath_depth_sim_depth)

# ROS 1: the node and the simulator node on a real rosmaster (a fresh one per test process, on a
# free loopback port), and the bag tools on bags written with the rosbag API (docs/ros.md, "Tests").
if(SAFERPATH_ROS_FOUND)
  saferpath_add_test(ros_node_tests LABELS ros SOURCES ros/ros_node_test.cpp ros/ros_processes.cpp
                     LINK saferpath_ros_support opencv_imgcodecs)
  target_compile_definitions(ros_node_tests PRIVATE SAFERPATH_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_dependencies(ros_node_tests saferpath_ros saferpath_sim_ros saferpath_plugins)
  saferpath_add_test(ros_bag_tests LABELS ros SOURCES ros/bag_tools_test.cpp ros/message_conversion_test.cpp
                     LINK saferpath_ros_support saferpath::experiment opencv_imgcodecs opencv_imgproc)
  add_dependencies(ros_bag_tests saferpath saferpath_plugins)
  add_test(NAME ros.launch_files_resolve
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/launch_files_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(ros.launch_files_resolve PROPERTIES LABELS ros TIMEOUT 120)
endif()
