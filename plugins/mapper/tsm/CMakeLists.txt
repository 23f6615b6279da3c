saferpath_add_plugin(saferpath_mapper_tsm
  SOURCES tsm_mapper.cpp free_space_classifier.cpp free_space_refinement.cpp signed_score.cpp tsm_score_field.cpp
  LINK opencv_imgproc)
