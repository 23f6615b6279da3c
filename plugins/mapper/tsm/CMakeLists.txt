# The batch score look-up, one translation unit per instruction set (score_lookup.h); an
# object library so that the plugin, its tests and its benchmarks share the compiled versions.
add_library(saferpath_tsm_score_lookup OBJECT score_lookup.cpp)
set_target_properties(saferpath_tsm_score_lookup PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(saferpath_tsm_score_lookup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saferpath_tsm_score_lookup PUBLIC saferpath_simd PRIVATE saferpath_warnings)
# The SDK's headers only (saferpath/lens_model.h: plain data and templates), not its library:
# the per-ISA files may call no function of another library (plugins/simd/lanes_one.h).
target_include_directories(saferpath_tsm_score_lookup PRIVATE $<TARGET_PROPERTY:saferpath_core,INTERFACE_INCLUDE_DIRECTORIES>)
saferpath_add_lane_sources(saferpath_tsm_score_lookup AVX2 score_lookup_avx2.cpp AVX512 score_lookup_avx512.cpp)

saferpath_add_plugin(saferpath_mapper_tsm
  SOURCES tsm_mapper.cpp tsm_parameters.cpp free_space_classifier.cpp free_space_refinement.cpp signed_score.cpp tsm_score_field.cpp
  LINK opencv_imgproc saferpath_tsm_score_lookup)
