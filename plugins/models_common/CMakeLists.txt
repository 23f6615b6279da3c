# Code shared by the learned-model plugins (gnm, vint, nomad guidance; depth_anything_v2
# depth): the inference session and its back ends (OpenCV DNN; libtorch when found), preprocessing, the context queue, the
# topological map and its navigator, action decoding, the GNM/ViNT guidance. A static library
# compiled into each of them; not a plugin itself.
add_library(saferpath_models_common STATIC
  inference_session.cpp
  onnx_graph_info.cpp
  onnx_session.cpp
  image_tensor.cpp
  context_queue.cpp
  topological_map.cpp
  topomap_navigator.cpp
  odometry_localisation.cpp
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

# The `torch` back end (TorchScript through libtorch), only where libtorch was found: one
# translation unit includes torch/script.h, so the rest of the plugins compile without it.
if(SAFERPATH_WITH_TORCH AND Torch_FOUND)
  add_library(saferpath_models_torch STATIC torch_session.cpp)
  target_include_directories(saferpath_models_torch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(saferpath_models_torch PUBLIC saferpath::core saferpath_opencv
                        PRIVATE torch nlohmann_json::nlohmann_json saferpath_warnings)
  set_target_properties(saferpath_models_torch PROPERTIES
    POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(saferpath_models_common PRIVATE SAFERPATH_HAVE_TORCH=1)
  target_link_libraries(saferpath_models_common PRIVATE saferpath_models_torch)
endif()
