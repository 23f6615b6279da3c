#pragma once
// The `octomap` mapper's metric memory: an octomap::OcTree in the odometry frame, fused scan by
// scan with ray clearing, and a DynamicEDTOctomap distance transform over a square window of it
// around the robot, restricted to the robot's height band. Each frame takes a snapshot of
// band-projected clearances around the robot (docs/algorithms.md, "Metric memory").

#include <cstddef>
#include <memory>
#include <string>

#include <octomap/OcTree.h>
#include <opencv2/core/mat.hpp>

#include "saferpath/geometry.h"

template <class TREE>
class DynamicEDTOctomapBase;

namespace saferpath::octomap_memory {

// What the memory keeps and how scans change it. Validated by the plugin's schema; the
// constructor re-checks the relations it relies on.
// No defaults here: the octomap schema holds them (memory_parameters.h; memory_defaults()).
struct MemorySettings {
  double resolution{};  // voxel edge, m
  double max_range{};    // rays are cut here (free up to the cut, no hit), m
  // Height band (z, m, odometry frame = robot frame on a flat floor): voxels in [band_min,
  // band_max) are what the robot can hit; the floor and overhangs above the robot are not.
  double band_min{};
  double band_max{};
  // Planar memory: the scans are level (the depth image reduced to a scan, or the ground
  // projection) and only the voxel layer at planar_height() is read; false = every layer of
  // the band (volumetric depth rays).
  bool planar{};
  double prob_hit{};    // occupancy probability of a voxel a ray ends in
  double prob_miss{};   // of a voxel a ray passes through
  double clamp_min{};  // occupancy clamping, so that a moved or mis-seen obstacle clears
  double clamp_max{};
  double occupancy_threshold{};
  double clearance_scale{};  // clearance (m) beyond the voxel boundary that scores -1
  // Distances are computed up to this (m) and reported as this beyond: the distance
  // transform's work per changed voxel grows with its square.
  double max_clearance{};
  double window{};          // side of the square the distance transform covers, m
  double field_radius{};     // half side of the square each snapshot covers, m
};

// One frame's view of the memory: the metric signed score of the band-projected map on a grid
// of voxel columns around the robot, in the odometry frame.
//   score: CV_32FC1; cell (row r, col c) is the voxel column centred at origin + resolution*(c, r)
//          (cols along odometry x, rows along y). s = clamp((resolution/2 - min(d, max_clearance))
//          / clearance_scale, -1, 1), with d the distance from the column's centre to the nearest
//          occupied voxel of the band (horizontal, between voxel centres; unknown voxels count as
//          free): > 0 in an occupied column, 0 half a voxel from it, negative beyond.
//   known: CV_8UC1, 255 where some voxel of the column's band was observed (free or occupied).
struct MetricGrid {
  cv::Mat score;
  cv::Mat known;
  Point2 origin;
  double resolution = 0.0;
};

// The map, its distance transform and the observed-column mask.
// Deterministic: the same scans in the same order give the same grids (OctoMap's key sets are
// unordered, but each voxel is updated once per scan, so the order does not change the result).
// Thread-safety: one thread at a time.
class OccupancyMemory {
 public:
  // Throws std::invalid_argument when a relation the schema states does not hold.
  explicit OccupancyMemory(const MemorySettings& settings);
  ~OccupancyMemory();
  OccupancyMemory(const OccupancyMemory&) = delete;
  OccupancyMemory& operator=(const OccupancyMemory&) = delete;

  // Forgets everything (a new episode).
  void clear();

  // Fuses one scan given in the odometry frame: every ray from `origin` to a point of `hits`
  // is free up to it and ends in an occupied voxel; every ray to a point of `free_ends` is free
  // up to it, without a hit (the floor, the sky, a view that ends). Rays longer than max_range
  // are cut there and end without a hit. Non-finite points are skipped; a non-finite origin
  // fuses nothing.
  void insert(const octomap::point3d& origin, const octomap::Pointcloud& hits, const octomap::Pointcloud& free_ends);

  // Brings the distance transform up to date (moving its window when `centre` comes within
  // field_radius + max_clearance of its border) and returns the grid of the square of half
  // side field_radius around `centre` (odometry frame). `centre` must be finite.
  MetricGrid snapshot(Point2 centre);

  // The height (m) of the layer a planar memory reads: the centre of the voxel layer holding the
  // middle of the band. Level scans run at this height.
  double planar_height() const;

  // The fused map (for writing it, and for tests).
  const octomap::OcTree& tree() const { return tree_; }
  // How many times the distance window was (re)built, the first one included.
  std::size_t window_builds() const { return window_builds_; }
  // Writes the map as an OctoMap binary tree (.bt, viewable in octovis). False on I/O failure.
  bool write_binary(const std::string& path) const;

 private:
  using Edt = DynamicEDTOctomapBase<octomap::OcTree>;
  // (Re)builds the distance transform and the known mask over the window centred at `centre`.
  void build_window(Point2 centre);
  // Marks the columns of the voxels changed since the last update as known.
  void mark_changed_columns();
  bool window_contains_field_around(Point2 centre) const;

  MemorySettings settings_;
  octomap::OcTree tree_;
  std::unique_ptr<Edt> edt_;
  octomap::OcTreeKey window_min_, window_max_;  // keys of the window's corner voxels (band included)
  cv::Mat window_known_;  // CV_8UC1 over the window's columns: rows = y keys, cols = x keys
  std::size_t window_builds_ = 0;
};

}  // namespace saferpath::octomap_memory
