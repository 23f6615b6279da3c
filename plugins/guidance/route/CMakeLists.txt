saferpath_add_plugin(saferpath_guidance_route
  SOURCES route_guidance.cpp route_parameters.cpp route_planner.cpp plan_cache.cpp route_follower.cpp ompl_log_router.cpp
  LINK saferpath_ompl)
