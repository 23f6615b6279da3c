configure_file(include/saferpath/version.h.in
               ${PROJECT_BINARY_DIR}/generated/include/saferpath/version.h @ONLY)

add_library(saferpath_core SHARED
  src/camera_model.cpp
  src/config_error.cpp
  src/config_loader.cpp
  src/config_node.cpp
  src/config_schemas.cpp
  src/config_scalars.cpp
  src/config_validation.cpp
  src/name_suggestion.cpp
  src/parameters_to_config.cpp
  src/frame_overlay.cpp
  src/geometry.cpp
  src/interfaces.cpp
  src/ipopt_lock.cpp
  src/logger.cpp
  src/parameters.cpp
  src/pipeline.cpp
  src/pipeline_document.cpp
  src/plugin_registry.cpp
  src/elf_check.cpp
  src/shipped_configs.cpp
  src/solve_time_limit.cpp
  src/random.cpp
  src/robot_description.cpp
  src/ros_node_settings.cpp
  src/score_field.cpp
  src/stage_timings.cpp
  src/trajectory.cpp
  src/tube.cpp
  src/unicycle.cpp
  src/value_types.cpp
)
add_library(saferpath::core ALIAS saferpath_core)
set_target_properties(saferpath_core PROPERTIES
  OUTPUT_NAME saferpath_core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${SAFERPATH_ABI_MAJOR}
  EXPORT_NAME core)
# Where `extends: "@saferpath/..."` points: the configs installed beside the core library
# (<prefix>/<datadir>/saferpath/configs, reached from <prefix>/<libdir>), else, in a build tree,
# the source tree's configs/.
file(RELATIVE_PATH SAFERPATH_LIB_TO_CONFIGS ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/saferpath/configs)
target_compile_definitions(saferpath_core PRIVATE SAFERPATH_LIB_TO_CONFIGS="${SAFERPATH_LIB_TO_CONFIGS}"
                           SAFERPATH_SOURCE_CONFIGS="${PROJECT_SOURCE_DIR}/configs")
target_include_directories(saferpath_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(saferpath_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(saferpath_core
  PUBLIC opencv_core
  PRIVATE opencv_imgproc opencv_calib3d yaml-cpp ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:saferpath_warnings>)
target_compile_features(saferpath_core PUBLIC cxx_std_17)

add_subdirectory(sim)
add_subdirectory(experiment)
if(SAFERPATH_ROS_FOUND)
  add_subdirectory(ros)  # before cli: `replay --bag` and `topomap from-bag` use its bag reading
endif()
add_subdirectory(cli)
