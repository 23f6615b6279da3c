# One folder per plugin library, grouped by interface: plugins/<interface>/<name>/. Each
# folder's CMakeLists.txt builds its library with saferpath_add_plugin() into the plugin folder
# (build/lib/saferpath/plugins).
set(SAFERPATH_PLUGIN_FOLDERS
  depth/sim_depth
  depth/given_depth
  depth/depth_anything_v2
  guidance/fixed
  guidance/route
  guidance/explore
  guidance/gnm
  guidance/vint
  guidance/nomad
  mapper/none
  mapper/tsm
  mapper/score_memory
  mapper/octomap
  refiner/passthrough
  refiner/mp_sves
  refiner/nlopt
  refiner/ipopt
  refiner/scaling_nlp
  supervisor/passthrough
  supervisor/emergency_indicator
  tracker/pd
  tracker/mpc
)
# Lane operations and CPU feature checks for code vectorised per instruction set (a static
# library, not a plugin; defines saferpath_add_lane_sources()).
add_subdirectory(simd)
# Code shared by several refiner plugins (a static library, not a plugin).
add_subdirectory(refiner/common)
# Code shared by the learned-model plugins (gnm, vint, nomad, depth_anything_v2).
add_subdirectory(models_common)

foreach(folder IN LISTS SAFERPATH_PLUGIN_FOLDERS)
  add_subdirectory(${folder})
endforeach()
