#include "occupancy_memory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <dynamicEDT3D/dynamicEDTOctomap.h>

namespace saferpath::octomap_memory {
namespace {

using octomap::OcTreeKey;

bool finite(const octomap::point3d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

void check(bool ok, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("octomap memory: ") + rule);
}

}  // namespace

OccupancyMemory::OccupancyMemory(const MemorySettings& settings) : settings_(settings), tree_(settings.resolution) {
  const MemorySettings& s = settings_;
  check(s.resolution > 0 && std::isfinite(s.resolution), "resolution must be > 0");
  check(s.max_range > 0, "max_range must be > 0");
  check(s.band_min < s.band_max, "band_min must be below band_max");
  check(s.prob_miss < 0.5 && s.prob_hit > 0.5, "prob_miss must be < 0.5 < prob_hit");
  check(s.clamp_min < s.occupancy_threshold && s.occupancy_threshold < s.clamp_max,
        "clamp_min < occupancy_threshold < clamp_max");
  check(s.clearance_scale > 0, "clearance_scale must be > 0");
  check(s.max_clearance > 0, "max_clearance must be > 0");
  check(s.window >= 2.0 * (s.field_radius + s.max_clearance + s.resolution),
        "window must be at least 2 (field_radius + max_clearance + resolution)");
  tree_.setProbHit(s.prob_hit);
  tree_.setProbMiss(s.prob_miss);
  tree_.setClampingThresMin(s.clamp_min);
  tree_.setClampingThresMax(s.clamp_max);
  tree_.setOccupancyThres(s.occupancy_threshold);
  // The band's voxel layers: those whose centre lies in [band_min, band_max].
  OcTreeKey lo = tree_.coordToKey(0.0, 0.0, s.band_min), hi = tree_.coordToKey(0.0, 0.0, s.band_max);
  if (tree_.keyToCoord(lo[2]) < s.band_min) ++lo[2];
  if (tree_.keyToCoord(hi[2]) > s.band_max) --hi[2];
  check(lo[2] <= hi[2], "the height band holds no voxel centre at this resolution");
  window_min_[2] = lo[2];
  window_max_[2] = hi[2];
  if (s.planar) window_min_[2] = window_max_[2] = tree_.coordToKey(0.0, 0.0, 0.5 * (s.band_min + s.band_max))[2];
}

OccupancyMemory::~OccupancyMemory() = default;

void OccupancyMemory::clear() {
  edt_.reset();
  tree_.clear();
  tree_.resetChangeDetection();
  window_known_.release();
  window_builds_ = 0;
}

void OccupancyMemory::insert(const octomap::point3d& origin, const octomap::Pointcloud& hits,
                             const octomap::Pointcloud& free_ends) {
  if (!finite(origin)) return;
  octomap::Pointcloud hit_points, free_points;
  for (const auto& p : hits)
    if (finite(p)) hit_points.push_back(p);
  for (const auto& p : free_ends)
    if (finite(p)) free_points.push_back(p);
  // OctoMap's own ray casting (computeUpdate, as insertPointCloud uses it); a free-ended ray's
  // end voxel is dropped, and a voxel some ray ends in is occupied whatever other rays say.
  octomap::KeySet free_cells, occupied_cells, free_only, unused_ends;
  tree_.computeUpdate(hit_points, origin, free_cells, occupied_cells, settings_.max_range);
  tree_.computeUpdate(free_points, origin, free_only, unused_ends, settings_.max_range);
  free_cells.insert(free_only.begin(), free_only.end());
  for (const OcTreeKey& k : free_cells)
    if (occupied_cells.find(k) == occupied_cells.end()) tree_.updateNode(k, false, /*lazy_eval=*/false);
  for (const OcTreeKey& k : occupied_cells) tree_.updateNode(k, true, /*lazy_eval=*/false);
  // (no lazy evaluation: the inner nodes along each path are updated)
}

bool OccupancyMemory::window_contains_field_around(Point2 centre) const {
  if (!edt_) return false;
  const double margin = settings_.field_radius + settings_.max_clearance;
  const double x_lo = tree_.keyToCoord(window_min_[0]), x_hi = tree_.keyToCoord(window_max_[0]);
  const double y_lo = tree_.keyToCoord(window_min_[1]), y_hi = tree_.keyToCoord(window_max_[1]);
  return centre.x - margin >= x_lo && centre.x + margin <= x_hi && centre.y - margin >= y_lo &&
         centre.y + margin <= y_hi;
}

void OccupancyMemory::build_window(Point2 centre) {
  const double half = 0.5 * settings_.window;
  const OcTreeKey lo = tree_.coordToKey(centre.x - half, centre.y - half, 0.0);
  const OcTreeKey hi = tree_.coordToKey(centre.x + half, centre.y + half, 0.0);
  window_min_[0] = lo[0], window_min_[1] = lo[1];
  window_max_[0] = hi[0], window_max_[1] = hi[1];
  const octomap::point3d bbx_min = tree_.keyToCoord(window_min_), bbx_max = tree_.keyToCoord(window_max_);
  // The transform reads the whole tree inside its box, so earlier change records are moot.
  tree_.resetChangeDetection();
  edt_.reset();
  const float max_distance = static_cast<float>(settings_.max_clearance + settings_.resolution);
  edt_ = std::make_unique<Edt>(max_distance, &tree_, bbx_min, bbx_max, /*treatUnknownAsOccupied=*/false);
  edt_->update(true);
  const int cols = window_max_[0] - window_min_[0] + 1, rows = window_max_[1] - window_min_[1] + 1;
  window_known_ = cv::Mat::zeros(rows, cols, CV_8UC1);
  const int depth = static_cast<int>(tree_.getTreeDepth());
  for (auto it = tree_.begin_leafs_bbx(bbx_min, bbx_max), end = tree_.end_leafs_bbx(); it != end; ++it) {
    const int size = 1 << (depth - static_cast<int>(it.getDepth()));
    const OcTreeKey corner = it.getIndexKey();  // the leaf's lowest key along every axis
    const int x0 = std::max<int>(corner[0], window_min_[0]), x1 = std::min<int>(corner[0] + size - 1, window_max_[0]);
    const int y0 = std::max<int>(corner[1], window_min_[1]), y1 = std::min<int>(corner[1] + size - 1, window_max_[1]);
    for (int y = y0; y <= y1; ++y) {
      unsigned char* row = window_known_.ptr<unsigned char>(y - window_min_[1]);
      for (int x = x0; x <= x1; ++x) row[x - window_min_[0]] = 255;
    }
  }
  ++window_builds_;
}

void OccupancyMemory::mark_changed_columns() {
  for (auto it = tree_.changedKeysBegin(), end = tree_.changedKeysEnd(); it != end; ++it) {
    const OcTreeKey& k = it->first;
    if (k[2] < window_min_[2] || k[2] > window_max_[2]) continue;
    if (k[0] < window_min_[0] || k[0] > window_max_[0] || k[1] < window_min_[1] || k[1] > window_max_[1]) continue;
    window_known_.at<unsigned char>(k[1] - window_min_[1], k[0] - window_min_[0]) = 255;
  }
}

MetricGrid OccupancyMemory::snapshot(Point2 centre) {
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y))
    throw std::invalid_argument("octomap memory: snapshot around a non-finite point");
  if (window_contains_field_around(centre)) {
    mark_changed_columns();
    edt_->update(true);  // consumes and resets the change records
  } else {
    build_window(centre);
  }
  const double res = settings_.resolution;
  const int n = static_cast<int>(std::ceil(settings_.field_radius / res));
  const OcTreeKey c = tree_.coordToKey(centre.x, centre.y, 0.0);
  const int x0 = std::max<int>(c[0] - n, window_min_[0]), x1 = std::min<int>(c[0] + n, window_max_[0]);
  const int y0 = std::max<int>(c[1] - n, window_min_[1]), y1 = std::min<int>(c[1] + n, window_max_[1]);
  MetricGrid grid;
  grid.resolution = res;
  grid.origin = {tree_.keyToCoord(static_cast<octomap::key_type>(x0)), tree_.keyToCoord(static_cast<octomap::key_type>(y0))};
  grid.score.create(y1 - y0 + 1, x1 - x0 + 1, CV_32FC1);
  grid.known.create(y1 - y0 + 1, x1 - x0 + 1, CV_8UC1);
  const double half_voxel = 0.5 * res, inv_scale = 1.0 / settings_.clearance_scale;
  const float cap = static_cast<float>(settings_.max_clearance);
  for (int y = y0; y <= y1; ++y) {
    float* score = grid.score.ptr<float>(y - y0);
    unsigned char* known = grid.known.ptr<unsigned char>(y - y0);
    const unsigned char* window_known = window_known_.ptr<unsigned char>(y - window_min_[1]);
    for (int x = x0; x <= x1; ++x) {
      float d = cap;
      for (int z = window_min_[2]; z <= window_max_[2]; ++z)
        d = std::min(d, edt_->getDistance_unsafe(OcTreeKey(static_cast<octomap::key_type>(x),
                                                            static_cast<octomap::key_type>(y),
                                                            static_cast<octomap::key_type>(z))));
      score[x - x0] = static_cast<float>(std::clamp((half_voxel - d) * inv_scale, -1.0, 1.0));
      known[x - x0] = window_known[x - window_min_[0]];
    }
  }
  return grid;
}

double OccupancyMemory::planar_height() const {
  return tree_.keyToCoord(tree_.coordToKey(0.0, 0.0, 0.5 * (settings_.band_min + settings_.band_max))[2]);
}

bool OccupancyMemory::write_binary(const std::string& path) const { return tree_.writeBinaryConst(path); }

}  // namespace saferpath::octomap_memory
