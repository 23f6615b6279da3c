# Finds every third-party library the build uses (see shared DEPENDENCIES notes in docs/).
# All of them are Debian packages installed by scripts/install-deps; their headers are
# included as SYSTEM so that our warning flags apply to our code only.

find_package(yaml-cpp 0.7 REQUIRED)
# Never link ${OpenCV_LIBS}: it drags in hundreds of shared objects. Link modules by name.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs dnn videoio)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # records, golden files, TorchScript interfaces

add_library(saferpath_opencv INTERFACE)
target_include_directories(saferpath_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(saferpath_opencv INTERFACE opencv_core opencv_imgproc)

if(SAFERPATH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SAFERPATH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Solvers used by the safety-layer plugins (MPC, NLopt and Ipopt refiners).
find_package(NLopt 2.7 REQUIRED)  # Debian ships two configs; ${NLOPT_LIBRARIES} works with either
add_library(saferpath_nlopt INTERFACE)
target_include_directories(saferpath_nlopt SYSTEM INTERFACE ${NLOPT_INCLUDE_DIRS})
target_link_libraries(saferpath_nlopt INTERFACE ${NLOPT_LIBRARIES})

find_package(PkgConfig REQUIRED)
# The pkg-config target adds -DHAVE_CSTDDEF, without which every Ipopt header fails.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
add_library(saferpath_ipopt INTERFACE)
target_link_libraries(saferpath_ipopt INTERFACE PkgConfig::IPOPT)
get_target_property(_ipopt_includes PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(PkgConfig::IPOPT PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "")
target_include_directories(saferpath_ipopt SYSTEM INTERFACE ${_ipopt_includes})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# OMPL (the `route` guidance planner). Its config gives variables only. Link libompl.so alone:
# ${OMPL_LIBRARIES} and ompl.pc name Boost .so files Debian does not install, and ompl.pc
# injects -std=c++14. OMPL's headers carry Eigen types (no -march=native anywhere).
find_package(ompl 1.5 REQUIRED)
find_library(OMPL_LIBRARY ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
add_library(saferpath_ompl INTERFACE)
target_include_directories(saferpath_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(saferpath_ompl INTERFACE ${OMPL_LIBRARY} Eigen3::Eigen)

# OctoMap and its dynamicEDT3D distance transform (the `octomap` mapper). The octomap config
# gives imported targets `octomap` / `octomath`; dynamicEDT3D gives variables only.
find_package(octomap 1.9 REQUIRED)
find_package(dynamicEDT3D 1.9 REQUIRED)
add_library(saferpath_octomap INTERFACE)
target_include_directories(saferpath_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS} ${DYNAMICEDT3D_INCLUDE_DIRS})
target_link_libraries(saferpath_octomap INTERFACE ${DYNAMICEDT3D_LIBRARIES} ${OCTOMAP_LIBRARIES})

# libtorch (optional): the `torch` inference back end of the learned plugins
# (plugins/models_common/torch_session.cpp). Debian: libtorch-dev, installed by
# scripts/install-deps. Without it the back end is not built and a config asking for it gets
# an error naming the package. Torch's config adds -D_GLIBCXX_USE_CXX11_ABI=1 (Debian's
# default already) to its imported target `torch`, whose headers are SYSTEM (imported).
option(SAFERPATH_WITH_TORCH "Build the libtorch (TorchScript) inference back end when libtorch is found" ON)
if(SAFERPATH_WITH_TORCH)
  find_package(Torch QUIET)
endif()
if(SAFERPATH_WITH_TORCH AND Torch_FOUND)
  message(STATUS "SaferPath: libtorch ${Torch_VERSION} found: the torch inference back end is built")
else()
  message(STATUS "SaferPath: no libtorch (libtorch-dev): the torch inference back end is not built")
endif()

# ROS 1 (optional): the saferpath_ros node, the simulator node and `replay --bag` /
# `topomap from-bag` (framework/ros, docs/ros.md). Debian 12: libroscpp-dev libsensor-msgs-dev
# libnav-msgs-dev libgeometry-msgs-dev librosbag-dev, installed by scripts/install-deps. Debian's
# ROS 1 ships no usable CMake or pkg-config files (the .pc files require packages that are not
# installed, such as message_runtime and pluginlib), so the libraries are found by name here.
# rosbag/bag.h includes pluginlib, which on Debian 12 is the ROS 2 (ament) package: its headers
# and those it includes (class_loader, rcpputils, rcutils, ament_index_cpp) sit one folder deeper,
# /usr/include/<name>/<name>/..., so those folders go on the include path.
option(SAFERPATH_WITH_ROS "Build the ROS 1 node and the rosbag tools when roscpp and rosbag are found" ON)
set(SAFERPATH_ROS_FOUND OFF)
if(SAFERPATH_WITH_ROS)
  find_path(SAFERPATH_ROS_INCLUDE_DIR ros/ros.h)
  find_path(SAFERPATH_ROSBAG_INCLUDE_DIR rosbag/bag.h)
  set(_saferpath_ros_libraries roscpp roscpp_serialization rostime cpp_common rosconsole xmlrpcpp rosbag_storage
      roslz4 console_bridge boost_system boost_filesystem boost_thread)
  set(_saferpath_ros_missing "")
  set(_saferpath_ros_paths "")
  foreach(_lib IN LISTS _saferpath_ros_libraries)
    find_library(SAFERPATH_ROS_LIB_${_lib} ${_lib})
    if(SAFERPATH_ROS_LIB_${_lib})
      list(APPEND _saferpath_ros_paths ${SAFERPATH_ROS_LIB_${_lib}})
    else()
      list(APPEND _saferpath_ros_missing ${_lib})
    endif()
  endforeach()
  set(_saferpath_ament_includes "")
  foreach(_pkg pluginlib class_loader rcpputils rcutils ament_index_cpp)
    if(EXISTS /usr/include/${_pkg}/${_pkg})
      list(APPEND _saferpath_ament_includes /usr/include/${_pkg})
    endif()
  endforeach()
  foreach(_header sensor_msgs/Image.h nav_msgs/Odometry.h geometry_msgs/Twist.h nav_msgs/Path.h)
    find_file(SAFERPATH_ROS_HEADER_${_header} ${_header} PATHS ${SAFERPATH_ROS_INCLUDE_DIR} NO_DEFAULT_PATH)
    if(NOT SAFERPATH_ROS_HEADER_${_header})
      list(APPEND _saferpath_ros_missing ${_header})
    endif()
  endforeach()
  if(SAFERPATH_ROS_INCLUDE_DIR AND SAFERPATH_ROSBAG_INCLUDE_DIR AND NOT _saferpath_ros_missing)
    set(SAFERPATH_ROS_FOUND ON)
    add_library(saferpath_ros1 INTERFACE)
    target_include_directories(saferpath_ros1 SYSTEM INTERFACE ${SAFERPATH_ROS_INCLUDE_DIR} ${_saferpath_ament_includes})
    target_link_libraries(saferpath_ros1 INTERFACE ${_saferpath_ros_paths})
    message(STATUS "SaferPath: ROS 1 (roscpp, rosbag) found: saferpath_ros, saferpath_sim_ros and the bag tools are built")
  else()
    message(STATUS "SaferPath: no ROS 1 (missing: ${_saferpath_ros_missing}; Debian: libroscpp-dev librosbag-dev "
                   "libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev): the ROS node and bag tools are not built")
  endif()
endif()
