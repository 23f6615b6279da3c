# The Ipopt set-up shared by every plugin that solves with Ipopt (refiners ipopt and scaling_nlp,
# the mpc tracker's Ipopt back end): a static library compiled into each; not a plugin itself.
add_library(saferpath_ipopt_common STATIC quiet_ipopt.cpp)
target_include_directories(saferpath_ipopt_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saferpath_ipopt_common PUBLIC saferpath::core saferpath_ipopt PRIVATE saferpath_warnings)
set_target_properties(saferpath_ipopt_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
