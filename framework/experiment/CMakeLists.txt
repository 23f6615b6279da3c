# saferpath::experiment — experiment files, closed-loop trials in the simulator, results
# folders and summaries (docs/experiments.md).
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the plugin libraries in manifest.json
# The git revision for manifest.json, refreshed at every build (not only at configure time).
set(SAFERPATH_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/saferpath_git_revision.h)
add_custom_target(saferpath_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SAFERPATH_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake
  BYPRODUCTS ${SAFERPATH_REVISION_HEADER}
  COMMENT "Git revision for manifest.json")

add_library(saferpath_experiment SHARED experiment_spec.cpp trial.cpp topomap_recording.cpp procedural_worlds.cpp dataset_generation.cpp text_files.cpp records.cpp summary.cpp paired_statistics.cpp runner.cpp results_lock.cpp progress_line.cpp file_digest.cpp figures.cpp worker_processes.cpp sweep.cpp shards.cpp results_files.cpp shell_words.cpp goal_approach.cpp method_selection.cpp)
add_library(saferpath::experiment ALIAS saferpath_experiment)
set_target_properties(saferpath_experiment PROPERTIES
  OUTPUT_NAME saferpath_experiment VERSION ${PROJECT_VERSION} SOVERSION ${SAFERPATH_ABI_MAJOR} EXPORT_NAME experiment)
target_link_libraries(saferpath_experiment PUBLIC saferpath::sim PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto opencv_imgproc opencv_imgcodecs opencv_videoio
                      $<BUILD_INTERFACE:saferpath_warnings>)
add_dependencies(saferpath_experiment saferpath_git_revision)
target_include_directories(saferpath_experiment PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
