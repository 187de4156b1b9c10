#include "asu_occupancy/occupancy_map.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "asu_core/timing.h"
#include "asu_occupancy/octree_keys.h"

namespace asu::occupancy {
namespace {

bool IsFinitePose(const Isometry3d& T) { return T.matrix().allFinite(); }

std::vector<std::uint64_t> SortedUniqueCodes(const std::vector<VoxelIndex>& voxels) {
  std::vector<std::uint64_t> codes;
  codes.reserve(voxels.size());
  for (const VoxelIndex& v : voxels) {
    octomap::OcTreeKey key;
    if (KeyOfVoxelIndex(v, &key)) codes.push_back(MortonOfKey(key));
  }
  std::sort(codes.begin(), codes.end());
  codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
  return codes;
}

}  // namespace

OccupancyMap::OccupancyMap(const OccupancyConfig& config)
    : config_(config),
      tree_(MakeOcTree(config)),
      hit_log_odds_(tree_->getProbHitLog()),
      miss_log_odds_(tree_->getProbMissLog()),
      clamp_min_(tree_->getClampingThresMinLog()),
      clamp_max_(tree_->getClampingThresMaxLog()),
      caster_(config.voxel_size_m, std::max(config.max_range_m, config.nan_clear_range_m),
              config.free_ray_mode),
      frontiers_(config),
      columns_(config),
      info_(config) {
  assert(config.validate().ok());
}

Status OccupancyMap::insertFrame(const DepthFrame& frame, const Isometry3d& T_map_optical,
                                 InsertStats* stats) {
  const Stopwatch watch;
  InsertStats local;
  InsertStats& st = stats ? *stats : local;
  st = InsertStats();
  if (Status s = frame.validate(); !s.ok()) return s;
  if (!IsFinitePose(T_map_optical)) return Status::Error("camera pose is not finite");
  const octomap::point3d origin = SensorOriginOf(T_map_optical);
  if (!caster_.originFits(*tree_, origin)) {
    return Status::Error("camera is outside the map's key range");
  }
  caster_.compute(*tree_, frame, T_map_optical, config_.max_range_m, config_.nan_clear_range_m,
                  &keys_, &st.pixels);
  if (st.pixels.hit + st.pixels.max_range + st.pixels.cleared == 0) {
    return Status::Error("no usable pixel: all " + std::to_string(st.pixels.skipped) +
                         " depths are NaN, infinite, zero or negative");
  }
  st.rays_outside = keys_.rays_outside;
  integrate(keys_, &st);
  st.insert_ms = watch.elapsedMs();
  return Status::Ok();
}

void OccupancyMap::integrateVoxels(const std::vector<VoxelIndex>& hits,
                                   const std::vector<VoxelIndex>& free, InsertStats* stats) {
  const std::vector<std::uint64_t> hit_codes = SortedUniqueCodes(hits);
  const std::vector<std::uint64_t> free_codes = SortedUniqueCodes(free);
  std::vector<std::uint64_t> free_only;
  std::set_difference(free_codes.begin(), free_codes.end(), hit_codes.begin(), hit_codes.end(),
                      std::back_inserter(free_only));
  FrameKeys keys;
  for (std::uint64_t c : hit_codes) keys.hits.push_back(KeyOfMorton(c));
  for (std::uint64_t c : free_only) keys.free.push_back(KeyOfMorton(c));
  integrate(keys, stats);
}

void OccupancyMap::stage(const octomap::OcTreeKey& key, float delta, bool may_create,
                         InsertStats* stats) {
  LogOddsMirror::Block* block = mirror_.find(key);
  const int i = LogOddsMirror::IndexInBlock(key);
  // OcTree::updateNode's own early exit: a node at its clamping bound cannot change. Misses on
  // voxels at the lower bound are most of a frame; they are told by a bit.
  if (block && delta <= 0.0f && block->atMin(i)) {
    ++stats->updates_skipped;
    return;
  }
  const float before = block ? block->log_odds[i] : std::nanf("");
  if (!std::isnan(before)) {
    if (delta >= 0.0f && before >= clamp_max_) {
      ++stats->updates_skipped;
      return;
    }
  } else if (!may_create) {
    ++stats->voxels_refused;
    return;
  }
  if (!block) block = mirror_.findOrCreate(key);
  // OcTreeNode::addValue then OccupancyOcTreeBase::updateNodeLogOdds, in the same float steps.
  float after = std::isnan(before) ? 0.0f : before;
  after += delta;
  if (after < clamp_min_) {
    after = clamp_min_;
  } else if (after > clamp_max_) {
    after = clamp_max_;
  }
  block->set(i, after, clamp_min_);
  updates_.push_back({MortonOfKey(key), delta});
  changes_.push_back({key, before, after});
}

void OccupancyMap::integrate(const FrameKeys& keys, InsertStats* stats) {
  InsertStats local;
  InsertStats& st = stats ? *stats : local;
  st.hit_voxels = keys.hits.size();
  st.free_voxels = keys.free.size();
  st.updates_skipped = st.voxels_refused = st.class_changes = 0;
  updates_.clear();
  changes_.clear();
  const bool may_create = tree_->size() < config_.max_nodes;
  for (const octomap::OcTreeKey& k : keys.hits) stage(k, hit_log_odds_, may_create, &st);
  for (const octomap::OcTreeKey& k : keys.free) stage(k, miss_log_odds_, may_create, &st);
  st.updates_applied = updates_.size();

  SortByMorton(&updates_, &sort_scratch_);
  ApplySortedUpdates(updates_, tree_.get());

  for (const Change& c : changes_) {
    const bool was_known = !std::isnan(c.before);
    entropy_.total_quanta +=
        QuantizedEntropy(c.after) - (was_known ? QuantizedEntropy(c.before) : 0);
    if (!was_known) ++entropy_.known_voxels;
    const VoxelClass before = ClassOfLogOdds(c.before);
    const VoxelClass after = ClassOfLogOdds(c.after);
    if (before == after) continue;
    ++st.class_changes;
    num_occupied_ += (after == VoxelClass::kOccupied) - (before == VoxelClass::kOccupied);
    num_free_ += (after == VoxelClass::kFree) - (before == VoxelClass::kFree);
    if (columns_.inBand(c.key)) {
      columns_.onClassChange(c.key, before, after);
      distance_stale_ = true;
    }
  }
  // Frontier checks read neighbours, so they run once the mirror holds the whole frame. Every
  // changed value changes its information cell; a voxel that became known may also change the
  // frontier flags of its 6 neighbours (those FrontierTracker::onClassChange rechecks).
  for (const Change& c : changes_) {
    const VoxelClass before = ClassOfLogOdds(c.before);
    if (before != ClassOfLogOdds(c.after)) frontiers_.onClassChange(c.key, before, &mirror_);
    if (before == VoxelClass::kUnknown) {
      info_.markVoxelAndNeighbours(c.key);
    } else {
      info_.markVoxel(c.key);
    }
  }
  info_.refresh(mirror_);
}

float OccupancyMap::logOdds(const VoxelIndex& v) const {
  octomap::OcTreeKey key;
  if (!KeyOfVoxelIndex(v, &key)) return std::nanf("");
  return mirror_.logOdds(key);
}

VoxelClass OccupancyMap::classOf(const VoxelIndex& v) const { return ClassOfLogOdds(logOdds(v)); }

double OccupancyMap::occupancyProbability(const VoxelIndex& v) const {
  return OccupancyProbability(logOdds(v));
}

double OccupancyMap::entropyNats(const VoxelIndex& v) const {
  return BinaryEntropyNats(logOdds(v));
}

bool OccupancyMap::isFrontier(const VoxelIndex& v) const {
  octomap::OcTreeKey key;
  return KeyOfVoxelIndex(v, &key) && frontiers_.isFrontier(key, mirror_);
}

std::vector<VoxelIndex> OccupancyMap::frontierVoxels() const {
  std::vector<VoxelIndex> out;
  for (const octomap::OcTreeKey& k : frontiers_.keys(mirror_)) out.push_back(VoxelIndexOfKey(k));
  return out;
}

const DistanceField& OccupancyMap::obstacleDistance() {
  if (distance_stale_) {
    distance_ = DistanceFieldOf(columns_.grid());
    distance_stale_ = false;
  }
  return distance_;
}

double OccupancyMap::distanceToObstacleM(double x_m, double y_m) {
  return obstacleDistance().distanceAtM(x_m, y_m);
}

}  // namespace asu::occupancy
