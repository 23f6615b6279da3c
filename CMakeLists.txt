cmake_minimum_required(VERSION 3.22)
project(saferpath VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Safe visual robot navigation: a plugin-based planning framework")

# ABI of the plugin hand-shake (framework/include/saferpath/plugin.h). Bump the major on any
# change to a public type or interface that a compiled plugin sees; bump the minor for
# additions that old plugins do not notice.
set(SAFERPATH_ABI_MAJOR 8)  # 8: Guidance::perturbed (imperfection episodes marked for training data); 7: Refinement::unchecked_claim (a supervisor re-checks an unverified claim); 6: ParameterSchema::add_check (schemas hold their cross-field checks); 5: ScoreField::observed()
set(SAFERPATH_ABI_MINOR 0)

option(SAFERPATH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SAFERPATH_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" OFF)
option(SAFERPATH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAFERPATH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Build tree mirrors the install tree: bin/, lib/, lib/saferpath/plugins/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(SAFERPATH_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/saferpath/plugins)
set(SAFERPATH_BUILD_PLUGIN_DIR ${PROJECT_BINARY_DIR}/${SAFERPATH_PLUGIN_SUBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_library(saferpath_warnings INTERFACE)
target_compile_options(saferpath_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SAFERPATH_WARNINGS_AS_ERRORS)
  target_compile_options(saferpath_warnings INTERFACE -Werror)
endif()

if(SAFERPATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/SaferpathPlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)

if(SAFERPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAFERPATH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
