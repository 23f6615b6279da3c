# Finds every third-party library the build uses (see shared DEPENDENCIES notes in docs/).
# All of them are Debian packages installed by scripts/install-deps; their headers are
# included as SYSTEM so that our warning flags apply to our code only.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
# Never link ${OpenCV_LIBS}: it drags in hundreds of shared objects. Link modules by name.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(Threads REQUIRED)

add_library(saferpath_opencv INTERFACE)
target_include_directories(saferpath_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(saferpath_opencv INTERFACE opencv_core opencv_imgproc)

if(SAFERPATH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SAFERPATH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
