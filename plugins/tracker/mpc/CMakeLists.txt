saferpath_add_plugin(saferpath_tracker_mpc
  SOURCES mpc_tracker.cpp mpc_settings.cpp control_bounds.cpp reference_resampler.cpp unicycle_shooting.cpp
          nlopt_backend.cpp ipopt_backend.cpp
  LINK saferpath_nlopt saferpath_ipopt_common)
