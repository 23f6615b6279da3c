# A host program that drives SaferPath plugins itself (docs/embedding.md): builds against an
# installed SaferPath SDK.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/saferpath/prefix && cmake --build build
#   build/host_program /path/to/saferpath/share/saferpath/configs/robots/turtlebot3.yaml
cmake_minimum_required(VERSION 3.22)
project(saferpath_host_program LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(saferpath 0.1 REQUIRED)

add_executable(host_program host_program.cpp)
target_link_libraries(host_program PRIVATE saferpath::core)
target_compile_options(host_program PRIVATE -Wall -Wextra -Wpedantic)
