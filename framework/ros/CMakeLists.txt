# saferpath_ros: the ROS 1 node, the simulator as a ROS robot, and bag reading (docs/ros.md).
# Built only where ROS 1 is found (cmake/Dependencies.cmake, SAFERPATH_ROS_FOUND).
add_library(saferpath_ros_support STATIC
  bag_reading.cpp
  message_conversion.cpp
  navigation_node.cpp
  odometry_history.cpp
  node_setup.cpp
  ros_parameters.cpp
  sim_ros_robot.cpp)
target_include_directories(saferpath_ros_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(saferpath_ros_support
  PUBLIC saferpath::core saferpath::experiment saferpath::sim saferpath_ros1 opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs saferpath_warnings)

add_executable(saferpath_ros saferpath_ros_main.cpp)
target_link_libraries(saferpath_ros PRIVATE saferpath_ros_support saferpath_warnings)
add_executable(saferpath_sim_ros saferpath_sim_ros_main.cpp)
target_link_libraries(saferpath_sim_ros PRIVATE saferpath_ros_support saferpath_warnings)
set_target_properties(saferpath_ros saferpath_sim_ros PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS saferpath_ros saferpath_sim_ros RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# A ROS package folder, so that `roslaunch saferpath_ros FILE.launch` and `rosrun` find the
# executables: package.xml, links to the executables and to the configs (where roslaunch finds
# the launch files, configs/ros/launch/, and where they name the configs, $(find saferpath_ros)/configs/...). The build tree's is
# build/ros_package/saferpath_ros; the installed one <prefix>/share/saferpath_ros. Put the folder
# above it on ROS_PACKAGE_PATH (docs/ros.md, "Launch files").
set(SAFERPATH_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros_package/saferpath_ros)
file(MAKE_DIRECTORY ${SAFERPATH_ROS_PACKAGE_DIR})
configure_file(package.xml.in ${SAFERPATH_ROS_PACKAGE_DIR}/package.xml @ONLY)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/configs ${SAFERPATH_ROS_PACKAGE_DIR}/configs SYMBOLIC)
add_custom_target(saferpath_ros_package ALL
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:saferpath_ros> ${SAFERPATH_ROS_PACKAGE_DIR}/saferpath_ros
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:saferpath_sim_ros> ${SAFERPATH_ROS_PACKAGE_DIR}/saferpath_sim_ros
  DEPENDS saferpath_ros saferpath_sim_ros
  COMMENT "ROS package folder ros_package/saferpath_ros")
install(FILES ${SAFERPATH_ROS_PACKAGE_DIR}/package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/saferpath_ros)
install(CODE "
  set(package \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/saferpath_ros)
  foreach(exe saferpath_ros saferpath_sim_ros)
    execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink ../../${CMAKE_INSTALL_BINDIR}/\${exe} \${package}/\${exe})
  endforeach()
  execute_process(COMMAND \${CMAKE_COMMAND} -E create_symlink ../saferpath/configs \${package}/configs)")
