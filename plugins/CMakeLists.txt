# One folder per plugin library, grouped by interface. Each builds into the plugin folder
# (build/lib/saferpath/plugins) with saferpath_add_plugin().
saferpath_add_plugin(saferpath_guidance_fixed SOURCES guidance/fixed/fixed_guidance.cpp)
saferpath_add_plugin(saferpath_mapper_none SOURCES mapper/none/uniform_mapper.cpp)
saferpath_add_plugin(saferpath_refiner_passthrough SOURCES refiner/passthrough/passthrough_refiner.cpp)
saferpath_add_plugin(saferpath_supervisor_passthrough SOURCES supervisor/passthrough/passthrough_supervisor.cpp)
saferpath_add_plugin(saferpath_tracker_pd SOURCES tracker/pd/pd_tracker.cpp)
