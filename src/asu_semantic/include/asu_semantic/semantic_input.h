// The network's input, defined once for training, inference and the dataset tool.
//
// The network labels one TSDF block (8^3 voxels) from a cube of kInputSizeVoxels^3 voxels: the
// block plus a halo of kHaloVoxels on every side read from the neighbouring blocks. Its receptive
// radius is at most kHaloVoxels, so a block's output depends on nothing outside that cube: a block
// needs recomputing exactly when a voxel of its cube changed (it or one of its 26 neighbours).
//
// Channels per voxel (tensor layout N x C x Z x Y x X, float32):
//   0  observed ? tsdf_m / truncation_distance_m (in [-1, 1]) : 0
//   1  observed ? 1 : 0                    (observed = weight > 0)
//   2  observed ? r / 255 - 0.5 : 0
//   3  observed ? g / 255 - 0.5 : 0
//   4  observed ? b / 255 - 0.5 : 0
//   5  (z of the voxel centre in the map frame, m - kHeightOffsetM) / kHeightScaleM
// Voxels of absent blocks are unobserved (channels 0-4 zero). The training script
// (training/asu_semnet/data.py) builds the same tensor from the dataset files.
#pragma once

#include <cstdint>

#include "asu_core/voxel_grid.h"
#include "asu_fusion/tsdf_volume.h"

namespace asu::semantic {

constexpr int kBlockSizeVoxels = 8;   // the network is trained for 8^3 blocks
constexpr int kHaloVoxels = 8;        // = receptive radius bound of the network
constexpr int kInputSizeVoxels = kBlockSizeVoxels + 2 * kHaloVoxels;  // 24
constexpr int kInputChannels = 6;
constexpr double kHeightOffsetM = 1.25;
constexpr double kHeightScaleM = 1.25;
constexpr int kInputVoxels = kInputSizeVoxels * kInputSizeVoxels * kInputSizeVoxels;
constexpr int kInputFloats = kInputChannels * kInputVoxels;
constexpr int kBlockVoxels = kBlockSizeVoxels * kBlockSizeVoxels * kBlockSizeVoxels;

// Surface voxels are the ones that get labels and the ones evaluation counts: observed voxels
// either within kSurfaceBandVoxels voxel sizes of the surface (IsInSurfaceBand), or on the near
// side of a zero crossing to an observed 6-neighbour (|tsdf| <= the neighbour's). The second case
// matters for surfaces seen at grazing angles (the floor, the ceiling): the projective distance
// stored there is several times the true one, so no voxel may fall inside the band.
constexpr double kSurfaceBandVoxels = 0.75;
inline bool IsInSurfaceBand(float tsdf_m, float weight, double voxel_size_m) {
  return weight > 0.0f && (tsdf_m < 0 ? -tsdf_m : tsdf_m) < kSurfaceBandVoxels * voxel_size_m;
}
// Writes 1 (surface) or 0 for the block's kBlockVoxels voxels (linear index order), reading the
// 6 neighbouring blocks of `volume` at the block's faces; returns the number of surface voxels.
// Non-finite values are never surface and never make a neighbour one.
int SurfaceMask(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block,
                std::uint8_t* mask);

// True when the volume's geometry is what the network was trained for (8^3 blocks); the
// voxel size and truncation are taken from the volume (the channels are normalised by them).
bool VolumeMatchesNetwork(const fusion::TsdfConfig& config);

// Writes the kInputFloats input floats of the block at block_index (channel-major, then z, y, x)
// to out. Non-finite TSDF or weight values in the cube are treated as unobserved and counted in
// *nonfinite_voxels when given.
void EncodeBlockInput(const fusion::TsdfVolume& volume, const BlockIndex& block_index, float* out,
                      int* nonfinite_voxels = nullptr);

// True when the block holds at least one surface voxel.
bool HasSurfaceVoxel(const fusion::TsdfVolume& volume, const fusion::TsdfBlock& block);

}  // namespace asu::semantic
