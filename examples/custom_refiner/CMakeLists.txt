# An out-of-tree SaferPath plugin project: builds against an installed SaferPath SDK.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/saferpath/prefix && cmake --build build
#   SAFERPATH_PLUGIN_PATH=$PWD/build/plugins saferpath plugins list
cmake_minimum_required(VERSION 3.22)
project(saferpath_custom_refiner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(saferpath 0.1 REQUIRED)

# One library, two plugin classes; each registers itself with SAFERPATH_REGISTER_PLUGIN.
saferpath_add_plugin(example_lateral_shift
  SOURCES lateral_shift_refiner.cpp wall_mapper.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
target_compile_options(example_lateral_shift PRIVATE -Wall -Wextra -Wpedantic)
