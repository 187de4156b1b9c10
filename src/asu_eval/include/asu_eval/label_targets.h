// Ground-truth targets for observed surface voxels: the one definition used by the training
// dataset (asu_semantic_dataset) and by the benchmark evaluation alike.
//
// A voxel's target is the simulator's ground-truth label at that voxel; where the ground truth
// has none (the fused surface lies up to a voxel off the true one: depth noise, the band of
// SurfaceMask), it is the label most frequent among the 26 neighbours that have one. Ground
// truth voxels of class 0 (unlabeled) count as "no ground truth".
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "asu_core/class_catalog.h"
#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_sim/ground_truth.h"

namespace asu::semantic {

// Class value written where a voxel has no target (not a surface voxel, or no ground truth near).
constexpr std::uint8_t kNoTargetClass = 255;
constexpr std::uint16_t kNoTargetInstance = 0;

class GroundTruthLookup {
 public:
  explicit GroundTruthLookup(const sim::GroundTruthGrid& grid);

  double voxelSizeM() const { return voxel_size_m_; }
  std::size_t size() const { return labels_.size(); }  // voxels with a class > 0

  // The ground truth at v if present; else, among the 26 neighbours with ground truth, the most
  // frequent class (ties: the smaller class id) with the instance of the first neighbour of that
  // class in scan order (dz, then dy, then dx, each from -1 to 1). False when v and all its
  // neighbours have none (*class_id and *instance_id are left untouched then).
  bool targetFor(const VoxelIndex& v, ClassId* class_id, InstanceId* instance_id) const;

 private:
  struct Label {
    ClassId class_id;
    InstanceId instance_id;
  };
  const Label* find(const VoxelIndex& v) const;

  double voxel_size_m_;
  std::unordered_map<VoxelIndex, Label, IndexHash> labels_;
};

// Targets of the block's voxels (linear index x + s*(y + s*z), s = block.block_size_voxels):
// class_out[i] = the target class where the voxel is a surface voxel (semantic_input.h:
// SurfaceMask, which reads the neighbouring blocks of `volume`) and lookup.targetFor() finds one,
// else kNoTargetClass; instance_out[i] likewise (else kNoTargetInstance). Both arrays hold s^3
// entries (s = 8). The volume's voxel size must be the lookup's (the two grids must be the same;
// asserted). Returns the number of voxels given a target.
int TargetsForBlock(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block,
                    const GroundTruthLookup& lookup, std::uint8_t* class_out,
                    std::uint16_t* instance_out);

}  // namespace asu::semantic
