# The `octomap` mapper: a metric memory (OcTree + DynamicEDTOctomap) around a per-frame mapper.
# The memory and its field are an object library so that the unit tests and the benchmark
# exercise the same compiled code as the plugin.
add_library(saferpath_octomap_memory OBJECT occupancy_memory.cpp memory_parameters.cpp octomap_score_field.cpp scan_sources.cpp fused_lookup.cpp)
set_target_properties(saferpath_octomap_memory PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(saferpath_octomap_memory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saferpath_octomap_memory PUBLIC saferpath::core saferpath_octomap saferpath_opencv opencv_calib3d
                      saferpath_simd PRIVATE saferpath_warnings)
# The field's batch fusion, one translation unit per instruction set (fused_lookup.h).
saferpath_add_lane_sources(saferpath_octomap_memory AVX2 fused_lookup_avx2.cpp AVX512 fused_lookup_avx512.cpp)
saferpath_add_plugin(saferpath_mapper_octomap SOURCES octomap_mapper.cpp LINK saferpath_octomap_memory)
