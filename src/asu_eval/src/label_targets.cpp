#include "asu_eval/label_targets.h"

#include <array>
#include <cassert>
#include <cmath>

#include "asu_semantic/semantic_input.h"

namespace asu::semantic {

GroundTruthLookup::GroundTruthLookup(const sim::GroundTruthGrid& grid)
    : voxel_size_m_(grid.voxel_size_m) {
  labels_.reserve(grid.voxels.size());
  for (const sim::LabeledVoxel& v : grid.voxels) {
    if (v.class_id == 0) continue;  // unlabeled counts as no ground truth
    labels_[v.index] = Label{v.class_id, v.instance_id};
  }
}

const GroundTruthLookup::Label* GroundTruthLookup::find(const VoxelIndex& v) const {
  const auto it = labels_.find(v);
  return it == labels_.end() ? nullptr : &it->second;
}

bool GroundTruthLookup::targetFor(const VoxelIndex& v, ClassId* class_id,
                                  InstanceId* instance_id) const {
  if (const Label* own = find(v)) {
    *class_id = own->class_id;
    *instance_id = own->instance_id;
    return true;
  }
  // The neighbours' labels in scan order; counted pairwise (at most 26), so any 16-bit class id
  // works, also ids beyond the catalog from a ground-truth file.
  std::array<Label, 26> found;
  int n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        if (const Label* l = find(v + VoxelIndex(dx, dy, dz))) found[n++] = *l;
      }
  if (n == 0) return false;
  int best = -1, best_count = 0;
  for (int i = 0; i < n; ++i) {
    int count = 0;
    for (int j = 0; j < n; ++j) count += found[j].class_id == found[i].class_id;
    const bool better =
        count > best_count || (count == best_count && found[i].class_id < found[best].class_id);
    if (better) {
      best = i;  // the first neighbour of its class wins: later ones of that class only tie
      best_count = count;
    }
  }
  *class_id = found[best].class_id;
  *instance_id = found[best].instance_id;
  return true;
}

int TargetsForBlock(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block,
                    const GroundTruthLookup& lookup, std::uint8_t* class_out,
                    std::uint16_t* instance_out) {
  const double voxel_size_m = volume.config().voxel_size_m;
  assert(std::abs(voxel_size_m - lookup.voxelSizeM()) <= 1e-9 * voxel_size_m);
  (void)voxel_size_m;
  const int s = block.block_size_voxels;
  assert(s == kBlockSizeVoxels);
  std::uint8_t surface[kBlockVoxels];
  SurfaceMask(volume, block, surface);
  const VoxelIndex origin = block.index * s;
  int targets = 0;
  for (int z = 0; z < s; ++z)
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) {
        const int i = x + s * (y + s * z);
        class_out[i] = kNoTargetClass;
        instance_out[i] = kNoTargetInstance;
        if (!surface[i]) continue;
        ClassId c;
        InstanceId inst;
        if (!lookup.targetFor(origin + VoxelIndex(x, y, z), &c, &inst)) continue;
        if (c >= kNoTargetClass) continue;  // not representable in the uint8 target
        class_out[i] = static_cast<std::uint8_t>(c);
        instance_out[i] = inst;
        ++targets;
      }
  return targets;
}

}  // namespace asu::semantic
