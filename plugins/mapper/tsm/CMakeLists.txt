# The batch score look-up, one translation unit per instruction set (score_lookup.h); an
# object library so that the plugin, its tests and its benchmarks compile the ISA flags once.
add_library(saferpath_tsm_score_lookup OBJECT score_lookup.cpp)
set_target_properties(saferpath_tsm_score_lookup PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(saferpath_tsm_score_lookup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  target_sources(saferpath_tsm_score_lookup PRIVATE score_lookup_avx2.cpp score_lookup_avx512.cpp)
  set_source_files_properties(score_lookup_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  # -Wno-maybe-uninitialized: GCC 12's avx512fintrin.h initialises its "undefined" vectors from
  # themselves, which its own warning flags (GCC bug 105593).
  set_source_files_properties(score_lookup_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
endif()
if(TARGET saferpath_warnings)
  target_link_libraries(saferpath_tsm_score_lookup PRIVATE saferpath_warnings)
endif()

saferpath_add_plugin(saferpath_mapper_tsm
  SOURCES tsm_mapper.cpp free_space_classifier.cpp free_space_refinement.cpp signed_score.cpp tsm_score_field.cpp
  LINK opencv_imgproc saferpath_tsm_score_lookup)
