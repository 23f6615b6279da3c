# Code shared by the learned-model plugins (gnm, vint, nomad guidance; depth_anything_v2
# depth): the checked ONNX session over OpenCV DNN, preprocessing, the context queue, the
# topological map and its navigator, action decoding, the GNM/ViNT guidance. A static library
# compiled into each of them; not a plugin itself.
add_library(saferpath_models_common STATIC
  onnx_graph_info.cpp
  onnx_session.cpp
  image_tensor.cpp
  context_queue.cpp
  topological_map.cpp
  topomap_navigator.cpp
  action_decoding.cpp
  navigation_parameters.cpp
  waypoint_network.cpp
  waypoint_guidance.cpp)
target_include_directories(saferpath_models_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(saferpath_models_common
  PUBLIC saferpath::core opencv_dnn opencv_imgproc
  PRIVATE opencv_imgcodecs saferpath_warnings)
set_target_properties(saferpath_models_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
