saferpath_add_plugin(saferpath_guidance_nomad SOURCES nomad_guidance.cpp nomad_model.cpp ddpm.cpp
  LINK saferpath_models_common)
