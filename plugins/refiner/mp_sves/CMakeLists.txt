saferpath_add_plugin(saferpath_refiner_mp_sves SOURCES mp_sves_refiner.cpp sves_optimizer.cpp sves_parameters.cpp
  LINK saferpath_refiner_common Eigen3::Eigen)
