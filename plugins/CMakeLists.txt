# One folder per plugin library, grouped by interface: plugins/<interface>/<name>/. Each
# folder's CMakeLists.txt builds its library with saferpath_add_plugin() into the plugin folder
# (build/lib/saferpath/plugins). The folders are discovered: a new plugin is one new folder
# whose CMakeLists.txt calls saferpath_add_plugin() (folders that do not, such as
# refiner/common, are the shared libraries added below).
file(GLOB SAFERPATH_PLUGIN_LISTS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
list(SORT SAFERPATH_PLUGIN_LISTS)
set(SAFERPATH_PLUGIN_FOLDERS)
foreach(list_file IN LISTS SAFERPATH_PLUGIN_LISTS)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${list_file} text)
  string(FIND "${text}" "saferpath_add_plugin(" at)
  if(at GREATER_EQUAL 0)
    get_filename_component(folder ${list_file} DIRECTORY)
    list(APPEND SAFERPATH_PLUGIN_FOLDERS ${folder})
  endif()
endforeach()
# Lane operations and CPU feature checks for code vectorised per instruction set (a static
# library, not a plugin; defines saferpath_add_lane_sources()).
add_subdirectory(simd)
# Code shared by several refiner plugins (a static library, not a plugin).
add_subdirectory(refiner/common)
# Code shared by the learned-model plugins (gnm, vint, nomad, depth_anything_v2).
add_subdirectory(models_common)
# The Ipopt set-up of every plugin that solves with Ipopt (ipopt, scaling_nlp, mpc).
add_subdirectory(ipopt_common)

foreach(folder IN LISTS SAFERPATH_PLUGIN_FOLDERS)
  add_subdirectory(${folder})
endforeach()

# Every in-tree plugin library, for what needs them all built (the tests, the demo).
add_custom_target(saferpath_plugins)
foreach(folder IN LISTS SAFERPATH_PLUGIN_FOLDERS)
  get_property(targets DIRECTORY ${folder} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "MODULE_LIBRARY")
      add_dependencies(saferpath_plugins ${target})
    endif()
  endforeach()
endforeach()
