# Code shared by the refiner plugins (compiled into each of them; not a plugin itself).
add_library(saferpath_refiner_common STATIC scaling_objective.cpp scaling_kernels.cpp objective_parameters.cpp
  smoothed_score_field.cpp scaling_verification.cpp)
target_include_directories(saferpath_refiner_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saferpath_refiner_common PUBLIC saferpath::core saferpath_simd PRIVATE saferpath_warnings)
saferpath_add_lane_sources(saferpath_refiner_common AVX2 scaling_kernels_avx2.cpp AVX512 scaling_kernels_avx512.cpp)
set_target_properties(saferpath_refiner_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
