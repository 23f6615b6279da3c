# One folder per plugin library, grouped by interface: plugins/<interface>/<name>/. Each
# folder's CMakeLists.txt builds its library with saferpath_add_plugin() into the plugin folder
# (build/lib/saferpath/plugins).
set(SAFERPATH_PLUGIN_FOLDERS
  guidance/fixed
  mapper/none
  refiner/passthrough
  supervisor/passthrough
  tracker/pd
)
foreach(folder IN LISTS SAFERPATH_PLUGIN_FOLDERS)
  add_subdirectory(${folder})
endforeach()
