// Saving and loading a whole TsdfVolume. Versioned little-endian binary format (version 1):
//
//   char[8]  magic "ASUTSDF\n"
//   uint32   version (1)
//   float64  voxel_size_m      uint32 block_size_voxels
//   float64  truncation_distance_m   float64 max_weight   (informative: how it was integrated)
//   uint64   number of blocks
//   per block, in BlockIndexLess order:
//     int32[3] block index, float32[n] tsdf_m, float32[n] weight, uint8[3n] rgb  (n = block_size^3,
//     voxel order x fastest as in the volume)
//   uint64   FNV-1a 64 hash of every preceding byte
//
// Saving writes a temporary file next to the target and renames it, so a failed save never leaves
// a half-written file under the target's name. Loading checks everything (magic, version,
// geometry, sizes, duplicates, values, hash, trailing bytes) and replaces the volume only when the
// whole file is good; errors name the file and what is wrong.
#pragma once

#include <string>

#include "asu_core/status.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::fusion {

constexpr std::uint32_t kVolumeFormatVersion = 1;

// What a volume file's header says (ReadVolumeHeader checks only the header).
struct VolumeFileInfo {
  std::uint32_t version = 0;
  double voxel_size_m = 0.0;
  int block_size_voxels = 0;
  double truncation_distance_m = 0.0;
  double max_weight = 0.0;
  std::uint64_t num_blocks = 0;
};

Status ReadVolumeHeader(const std::string& path, VolumeFileInfo* info);

Status SaveVolume(const TsdfVolume& volume, const std::string& path);

// The file's voxel size and block size must equal the volume's, and its block count must not
// exceed the volume's max_blocks; on any error *volume is left unchanged.
Status LoadVolume(const std::string& path, TsdfVolume* volume);

}  // namespace asu::fusion
