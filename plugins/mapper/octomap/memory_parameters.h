#pragma once
// The octomap mapper's parameters (all but its `mapper:` sub-plugin), declared once; the
// memory's keys bound to MemorySettings (saferpath/parameter_binding.h), which has no defaults
// of its own.

#include "occupancy_memory.h"
#include "saferpath/parameter_binding.h"

namespace saferpath::octomap_memory {

// source, the memory's keys (resolution ... field_radius; `planar` from depth_mode and source),
// pixel_stride, depth_mode, in_view, unobserved, unobserved_value, write_maps, and the
// cross-field rules of the memory.
const BoundParameters<MemorySettings>& memory_parameters();

// Every default.
MemorySettings memory_defaults();

}  // namespace saferpath::octomap_memory
