add_executable(saferpath
  main.cpp
  arguments.cpp
  plugin_commands.cpp
  config_commands.cpp
  dry_run.cpp
  run_command.cpp
  experiment_arguments.cpp
  replay_command.cpp
  replay_inputs.cpp
  replay_folder_source.cpp
  schema_tables.cpp
  topomap_command.cpp
  dataset_command.cpp
  merge_command.cpp
  slurm_command.cpp
  slurm_scripts.cpp)
target_link_libraries(saferpath PRIVATE saferpath::core saferpath::experiment opencv_imgcodecs opencv_imgproc
                      opencv_videoio saferpath_warnings)
if(SAFERPATH_ROS_FOUND)
  target_sources(saferpath PRIVATE replay_bag_source.cpp topomap_from_bag_command.cpp)
  target_link_libraries(saferpath PRIVATE saferpath_ros_support)
else()
  target_sources(saferpath PRIVATE ros_commands_unavailable.cpp)
endif()
set_target_properties(saferpath PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS saferpath RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
