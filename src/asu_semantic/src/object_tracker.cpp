#include "asu_semantic/object_tracker.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <string>
#include <tuple>
#include <unordered_map>

namespace asu::semantic {
namespace {

// A voxel index packed into 64 bits (21 bits per axis, offset by 2^20; x most significant), so
// that sorting keys sorts indices and a neighbour's key is the key plus a constant. Coordinates
// are limited to +-kMaxAbsIndex so that a neighbour's coordinate never leaves its 21 bits.
constexpr int kAxisBits = 21;
constexpr std::int64_t kAxisOffset = std::int64_t{1} << (kAxisBits - 1);
constexpr int kMaxAbsIndex = (1 << (kAxisBits - 1)) - 2;
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << kAxisBits) - 1;

std::uint64_t PackIndex(const VoxelIndex& v) {
  return (static_cast<std::uint64_t>(v.x() + kAxisOffset) << (2 * kAxisBits)) |
         (static_cast<std::uint64_t>(v.y() + kAxisOffset) << kAxisBits) |
         static_cast<std::uint64_t>(v.z() + kAxisOffset);
}

VoxelIndex UnpackIndex(std::uint64_t key) {
  return VoxelIndex(
      static_cast<int>(static_cast<std::int64_t>(key >> (2 * kAxisBits)) - kAxisOffset),
      static_cast<int>(static_cast<std::int64_t>((key >> kAxisBits) & kAxisMask) - kAxisOffset),
      static_cast<int>(static_cast<std::int64_t>(key & kAxisMask) - kAxisOffset));
}

std::string IndexText(const VoxelIndex& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

struct ObjectVoxel {
  std::uint64_t key;
  ClassId class_id;
  float confidence;
};

struct Component {
  ClassId class_id = 0;
  int num_voxels = 0;
  VoxelIndex min_index, max_index;
  std::array<std::int64_t, 3> index_sum{{0, 0, 0}};
  double confidence_sum = 0.0;
  bool kept = false;
  bool has_overlap = false;  // shares a voxel with a previous instance of its class
  ObjectId id = 0;
  bool changed = true;
};

// Key offsets of the neighbours that come before a voxel in key order (half of them; the other
// half see it as their predecessor).
std::vector<std::int64_t> PrecedingNeighbourKeyOffsets(int connectivity) {
  std::vector<std::int64_t> offsets;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const int order = std::abs(dx) + std::abs(dy) + std::abs(dz);
        if (order == 0 || (connectivity == 6 && order > 1) || (connectivity == 18 && order > 2))
          continue;
        const std::int64_t offset =
            dx * (std::int64_t{1} << (2 * kAxisBits)) + dy * (std::int64_t{1} << kAxisBits) + dz;
        if (offset < 0) offsets.push_back(offset);
      }
  return offsets;
}

int FindRoot(std::vector<int>* parent, int i) {
  std::vector<int>& p = *parent;
  while (p[i] != i) {
    p[i] = p[p[i]];  // path halving
    i = p[i];
  }
  return i;
}

// Connected components of voxels (sorted by key) sharing one class; component[i] is the
// component of voxel i. Components are numbered in the order of their smallest key.
//
// Neighbours are found without hashing: for each preceding-neighbour offset, the neighbour keys
// key[i] + offset ascend with i, so one cursor per offset walks the sorted array once. Sets are
// joined under their smallest voxel (union-find), which keeps the numbering deterministic.
std::vector<Component> LabelComponents(const std::vector<ObjectVoxel>& voxels, int connectivity,
                                       std::vector<int>* component) {
  const int n = static_cast<int>(voxels.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  for (const std::int64_t offset : PrecedingNeighbourKeyOffsets(connectivity)) {
    int cursor = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t target = voxels[i].key + static_cast<std::uint64_t>(offset);
      while (voxels[cursor].key < target) ++cursor;  // stops at i at the latest (target < key)
      if (voxels[cursor].key != target || voxels[cursor].class_id != voxels[i].class_id) continue;
      const int a = FindRoot(&parent, i), b = FindRoot(&parent, cursor);
      if (a < b) parent[b] = a;
      if (b < a) parent[a] = b;
    }
  }
  component->assign(n, -1);
  std::vector<Component> components;
  for (int i = 0; i < n; ++i) {
    const int root = FindRoot(&parent, i);  // root <= i: the component's first voxel
    if (root == i) {
      (*component)[i] = static_cast<int>(components.size());
      Component comp;
      comp.class_id = voxels[i].class_id;
      comp.min_index = comp.max_index = UnpackIndex(voxels[i].key);
      components.push_back(comp);
    } else {
      (*component)[i] = (*component)[root];
    }
    Component& comp = components[(*component)[i]];
    const VoxelIndex index = UnpackIndex(voxels[i].key);
    ++comp.num_voxels;
    comp.min_index = comp.min_index.cwiseMin(index);
    comp.max_index = comp.max_index.cwiseMax(index);
    for (int axis = 0; axis < 3; ++axis) comp.index_sum[axis] += index[axis];
    comp.confidence_sum += voxels[i].confidence;
  }
  return components;
}

struct Overlap {
  ObjectId previous_id;
  int component;
  int num_voxels;
};

// Shared voxels between the components (kept ones only) and the previous instances' voxels
// (sorted by key, with fields key, id, class_id), per pair, sorted by previous id, then
// descending count, then component.
template <typename TrackedVoxel>
std::vector<Overlap> CountOverlaps(const std::vector<ObjectVoxel>& voxels,
                                   const std::vector<int>& component,
                                   const std::vector<Component>& components,
                                   const std::vector<TrackedVoxel>& previous) {
  std::unordered_map<std::uint64_t, int> counts;
  std::size_t p = 0;
  for (std::size_t i = 0; i < voxels.size() && p < previous.size(); ++i) {
    while (p < previous.size() && previous[p].key < voxels[i].key) ++p;
    if (p == previous.size() || previous[p].key != voxels[i].key) continue;
    const int c = component[i];
    if (!components[c].kept || previous[p].class_id != voxels[i].class_id) continue;
    ++counts[(static_cast<std::uint64_t>(c) << 32) | previous[p].id];
  }
  std::vector<Overlap> overlaps;
  overlaps.reserve(counts.size());
  for (const auto& [pair, n] : counts)
    overlaps.push_back(
        {static_cast<ObjectId>(pair & 0xffffffffu), static_cast<int>(pair >> 32), n});
  std::sort(overlaps.begin(), overlaps.end(), [](const Overlap& a, const Overlap& b) {
    return std::make_tuple(a.previous_id, -a.num_voxels, a.component) <
           std::make_tuple(b.previous_id, -b.num_voxels, b.component);
  });
  return overlaps;
}

Eigen::AlignedBox3d ComponentBox(const Component& c, double s) {
  return Eigen::AlignedBox3d(c.min_index.cast<double>() * s,
                             (c.max_index.cast<double>() + Eigen::Vector3d::Ones()) * s);
}

}  // namespace

std::vector<ClassId> DefaultObjectClasses() {
  std::vector<ClassId> classes;
  for (int c = ToId(SemanticClass::kCeiling) + 1; c < kNumClasses; ++c)
    classes.push_back(static_cast<ClassId>(c));
  return classes;
}

ObjectTrackerConfig TunedObjectTrackerConfig() {
  ObjectTrackerConfig config;
  config.min_voxels = 120;
  config.min_confidence = 0.7f;
  return config;
}

Status ObjectTrackerConfig::validate() const {
  if (object_classes.empty()) return Status::Error("object_classes: must not be empty");
  std::array<bool, kNumClasses> seen{};
  for (const ClassId c : object_classes) {
    if (c == 0 || c >= kNumClasses)
      return Status::Error("object_classes: class id " + std::to_string(c) + " not in 1.." +
                           std::to_string(kNumClasses - 1));
    if (seen[c]) return Status::Error("object_classes: class id " + std::to_string(c) + " twice");
    seen[c] = true;
  }
  if (min_voxels < 1) return Status::Error("min_voxels: must be >= 1");
  if (!(min_confidence >= 0.0f && min_confidence <= 1.0f))
    return Status::Error("min_confidence: must be in [0, 1]");
  if (connectivity != 6 && connectivity != 18 && connectivity != 26)
    return Status::Error("connectivity: must be 6, 18 or 26, got " + std::to_string(connectivity));
  if (!(fallback_box_iou > 0.0 && fallback_box_iou <= 1.0))
    return Status::Error("fallback_box_iou: must be in (0, 1]");
  return Status::Ok();
}

double Box3dIou(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  if (a.isEmpty() || b.isEmpty()) return 0.0;
  const Eigen::Vector3d lo = a.min().cwiseMax(b.min());
  const Eigen::Vector3d hi = a.max().cwiseMin(b.max());
  const Eigen::Vector3d overlap = (hi - lo).cwiseMax(0.0);
  const double intersection = overlap.prod();
  const double union_volume = a.sizes().prod() + b.sizes().prod() - intersection;
  return union_volume > 0.0 ? intersection / union_volume : 0.0;
}

ObjectTracker::ObjectTracker(const ObjectTrackerConfig& config) : config_(config) {
  assert(config_.validate().ok());
}

void ObjectTracker::reset() {
  instances_.clear();
  tracked_voxels_.clear();
  voxel_size_m_ = 0.0;
  update_count_ = 0;
}

ObjectId ObjectTracker::instanceAt(const VoxelIndex& v) const {
  if ((v.array().abs() > kMaxAbsIndex).any()) return 0;
  const std::uint64_t key = PackIndex(v);
  const auto it =
      std::lower_bound(tracked_voxels_.begin(), tracked_voxels_.end(), key,
                       [](const TrackedVoxel& t, std::uint64_t k) { return t.key < k; });
  return (it != tracked_voxels_.end() && it->key == key) ? it->id : 0;
}

Status ObjectTracker::update(const std::vector<LabeledVoxel>& voxels, double voxel_size_m,
                             ObjectUpdate* result) {
  assert(result != nullptr);
  if (!(std::isfinite(voxel_size_m) && voxel_size_m > 0.0))
    return Status::Error("voxel_size_m: must be positive and finite");
  if (voxel_size_m_ > 0.0 && std::abs(voxel_size_m - voxel_size_m_) > 1e-9 * voxel_size_m_)
    return Status::Error("voxel_size_m: " + std::to_string(voxel_size_m) +
                         " differs from the previous update's " + std::to_string(voxel_size_m_));
  std::array<bool, kNumClasses> is_object{};
  for (const ClassId c : config_.object_classes) is_object[c] = true;

  // Object voxels only (walls, floors and ceilings are most of a house), sorted by index.
  std::vector<ObjectVoxel> object_voxels;
  for (const LabeledVoxel& v : voxels) {
    if (v.class_id >= kNumClasses)
      return Status::Error("class id " + std::to_string(v.class_id) + " out of range at voxel " +
                           IndexText(v.index));
    if (!(v.confidence >= 0.0f && v.confidence <= 1.0f))
      return Status::Error("confidence " + std::to_string(v.confidence) +
                           " not in [0, 1] at voxel " + IndexText(v.index));
    if (!is_object[v.class_id]) continue;
    if ((v.index.array().abs() > kMaxAbsIndex).any())
      return Status::Error("voxel index " + IndexText(v.index) + " beyond +-" +
                           std::to_string(kMaxAbsIndex));
    object_voxels.push_back({PackIndex(v.index), v.class_id, v.confidence});
  }
  std::sort(object_voxels.begin(), object_voxels.end(),
            [](const ObjectVoxel& a, const ObjectVoxel& b) { return a.key < b.key; });
  for (std::size_t i = 1; i < object_voxels.size(); ++i)
    if (object_voxels[i].key == object_voxels[i - 1].key)
      return Status::Error("voxel " + IndexText(UnpackIndex(object_voxels[i].key)) +
                           " listed twice");

  std::vector<int> component;
  std::vector<Component> components =
      LabelComponents(object_voxels, config_.connectivity, &component);
  ObjectUpdate out;
  out.update_number = update_count_ + 1;
  out.num_object_voxels = static_cast<int>(object_voxels.size());
  out.num_components = static_cast<int>(components.size());
  for (Component& c : components) {
    c.kept = c.num_voxels >= config_.min_voxels &&
             c.confidence_sum >= static_cast<double>(config_.min_confidence) * c.num_voxels;
    out.num_dropped_components += c.kept ? 0 : 1;
  }

  // Step 1: ids by voxel overlap, oldest previous instance first.
  const std::vector<Overlap> overlaps =
      CountOverlaps(object_voxels, component, components, tracked_voxels_);
  // Position in instances_ (sorted by id) of a previous id.
  auto previous_position = [this](ObjectId id) {
    return static_cast<std::size_t>(
        std::lower_bound(instances_.begin(), instances_.end(), id,
                         [](const ObjectInstance& o, ObjectId i) { return o.id < i; }) -
        instances_.begin());
  };
  std::vector<bool> previous_matched(instances_.size(), false);
  std::vector<bool> previous_overlapped(instances_.size(), false);
  for (std::size_t g = 0; g < overlaps.size();) {
    std::size_t end = g;
    while (end < overlaps.size() && overlaps[end].previous_id == overlaps[g].previous_id) ++end;
    const std::size_t p = previous_position(overlaps[g].previous_id);
    previous_overlapped[p] = true;
    for (std::size_t k = g; k < end; ++k) components[overlaps[k].component].has_overlap = true;
    for (std::size_t k = g; k < end; ++k) {
      Component& c = components[overlaps[k].component];
      if (c.id != 0) continue;
      const ObjectInstance& previous = instances_[p];
      c.id = previous.id;
      previous_matched[p] = true;
      const float confidence = static_cast<float>(c.confidence_sum / c.num_voxels);
      c.changed = overlaps[k].num_voxels != previous.num_voxels ||
                  c.num_voxels != previous.num_voxels || confidence != previous.confidence;
      break;
    }
    g = end;
  }

  // Step 2: box IoU for components and previous instances that share no voxel at all.
  struct BoxPair {
    double iou;
    ObjectId previous_id;
    std::size_t previous;
    int component;
  };
  std::vector<BoxPair> box_pairs;
  for (std::size_t p = 0; p < instances_.size(); ++p) {
    if (previous_overlapped[p]) continue;
    for (std::size_t c = 0; c < components.size(); ++c) {
      const Component& comp = components[c];
      if (!comp.kept || comp.has_overlap || comp.class_id != instances_[p].class_id) continue;
      const double iou = Box3dIou(ComponentBox(comp, voxel_size_m), instances_[p].box_map_m);
      if (iou >= config_.fallback_box_iou)
        box_pairs.push_back({iou, instances_[p].id, p, static_cast<int>(c)});
    }
  }
  std::sort(box_pairs.begin(), box_pairs.end(), [](const BoxPair& a, const BoxPair& b) {
    return std::make_tuple(-a.iou, a.previous_id, a.component) <
           std::make_tuple(-b.iou, b.previous_id, b.component);
  });
  for (const BoxPair& pair : box_pairs) {
    Component& c = components[pair.component];
    if (c.id != 0 || previous_matched[pair.previous]) continue;
    c.id = pair.previous_id;
    c.changed = true;
    previous_matched[pair.previous] = true;
  }

  // Step 3: new ids, then the instances.
  std::vector<ObjectInstance> instances;
  for (Component& c : components) {
    if (!c.kept) continue;
    ObjectInstance o;
    const ObjectInstance* previous = nullptr;
    if (c.id == 0) {
      c.id = next_id_++;
      o.first_seen_update = out.update_number;
      out.added_ids.push_back(c.id);
    } else {
      previous = &instances_[previous_position(c.id)];
      o.first_seen_update = previous->first_seen_update;
      if (c.changed) out.changed_ids.push_back(c.id);
    }
    o.id = c.id;
    o.class_id = c.class_id;
    o.num_voxels = c.num_voxels;
    o.box_map_m = ComponentBox(c, voxel_size_m);
    const Eigen::Vector3d index_mean(static_cast<double>(c.index_sum[0]),
                                     static_cast<double>(c.index_sum[1]),
                                     static_cast<double>(c.index_sum[2]));
    o.centroid_map_m = (index_mean / c.num_voxels + Eigen::Vector3d::Constant(0.5)) * voxel_size_m;
    o.confidence = static_cast<float>(c.confidence_sum / c.num_voxels);
    o.last_changed_update =
        (previous == nullptr || c.changed) ? out.update_number : previous->last_changed_update;
    instances.push_back(o);
  }
  std::sort(instances.begin(), instances.end(),
            [](const ObjectInstance& a, const ObjectInstance& b) { return a.id < b.id; });
  for (std::size_t p = 0; p < instances_.size(); ++p)
    if (!previous_matched[p]) out.removed_ids.push_back(instances_[p].id);
  std::sort(out.added_ids.begin(), out.added_ids.end());
  std::sort(out.changed_ids.begin(), out.changed_ids.end());

  // Commit (no error can happen past the input checks).
  tracked_voxels_.clear();
  for (std::size_t i = 0; i < object_voxels.size(); ++i) {
    const Component& c = components[component[i]];
    if (c.kept) tracked_voxels_.push_back({object_voxels[i].key, c.id, c.class_id});
  }
  instances_ = std::move(instances);
  voxel_size_m_ = voxel_size_m;
  update_count_ = out.update_number;
  out.instances = instances_;
  *result = std::move(out);
  return Status::Ok();
}

}  // namespace asu::semantic
