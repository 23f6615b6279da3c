# Lane operations for code written once and compiled per instruction set (lanes_*.h), and the
# CPU feature checks that pick a version at run time (a static library, not a plugin).
add_library(saferpath_simd STATIC cpu_features.cpp)
set_target_properties(saferpath_simd PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(saferpath_simd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET saferpath_warnings)
  target_link_libraries(saferpath_simd PRIVATE saferpath_warnings)
endif()

# saferpath_add_lane_sources(<target> AVX2 <files...> AVX512 <files...>)
# Adds the files to <target> on x86-64, compiled for their instruction set with
# -ffp-contract=off (no fused multiply-add: every version rounds like the portable one). They
# must include only lanes_*.h and plain-data headers (lanes_one.h explains why).
function(saferpath_add_lane_sources target)
  cmake_parse_arguments(ARG "" "" "AVX2;AVX512" ${ARGN})
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
    return()
  endif()
  target_sources(${target} PRIVATE ${ARG_AVX2} ${ARG_AVX512})
  set_source_files_properties(${ARG_AVX2} PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  # -Wno-maybe-uninitialized: GCC 12's avx512fintrin.h initialises its "undefined" vectors from
  # themselves, which its own warning flags (GCC bug 105593).
  set_source_files_properties(${ARG_AVX512} PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized")
endfunction()
