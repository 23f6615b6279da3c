# saferpath::sim — world, ray-cast camera renderer, simulated robot and command latency
# (docs/simulator.md).
add_library(saferpath_sim SHARED
  camera_renderer.cpp
  latency.cpp
  obstacle.cpp
  obstacle_grid.cpp
  prism_intersection.cpp
  randomiser.cpp
  reachability.cpp
  sim_robot.cpp
  world.cpp
  world_from_parameters.cpp
  world_schema.cpp
)
add_library(saferpath::sim ALIAS saferpath_sim)
set_target_properties(saferpath_sim PROPERTIES
  OUTPUT_NAME saferpath_sim
  VERSION ${PROJECT_VERSION}
  SOVERSION ${SAFERPATH_ABI_MAJOR}
  EXPORT_NAME sim)
target_link_libraries(saferpath_sim
  PUBLIC saferpath::core
  PRIVATE opencv_calib3d opencv_imgproc $<BUILD_INTERFACE:saferpath_warnings>)
