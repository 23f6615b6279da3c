# saferpath::experiment — experiment files, closed-loop trials in the simulator, results
# folders and summaries (docs/experiments.md).
find_package(nlohmann_json 3 REQUIRED)
find_package(Git QUIET)
set(SAFERPATH_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0)
    set(SAFERPATH_GIT_REVISION ${_rev})
  endif()
endif()

add_library(saferpath_experiment SHARED experiment_spec.cpp trial.cpp records.cpp summary.cpp runner.cpp figures.cpp worker_processes.cpp)
add_library(saferpath::experiment ALIAS saferpath_experiment)
set_target_properties(saferpath_experiment PROPERTIES
  OUTPUT_NAME saferpath_experiment VERSION ${PROJECT_VERSION} SOVERSION ${SAFERPATH_ABI_MAJOR} EXPORT_NAME experiment)
target_link_libraries(saferpath_experiment PUBLIC saferpath::sim PRIVATE nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs opencv_videoio
                      $<BUILD_INTERFACE:saferpath_warnings>)
# The revision at configure time (re-run cmake to refresh it).
target_compile_definitions(saferpath_experiment PRIVATE SAFERPATH_GIT_REVISION="${SAFERPATH_GIT_REVISION}")
