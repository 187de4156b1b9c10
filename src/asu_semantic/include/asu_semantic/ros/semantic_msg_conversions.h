// Conversions between the semantic map and ROS messages, as free functions (tested without a
// roscore). They take the map's block store (SemanticMap::blocks()) rather than the map, so that
// tests can build blocks by hand.
#pragma once

#include <asu_msgs/SemanticBlock.h>
#include <asu_msgs/SemanticBlocks.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "asu_core/class_catalog.h"
#include "asu_core/status.h"
#include "asu_core/voxel_grid.h"
#include "asu_semantic/semantic_map.h"

namespace asu::semantic {

using SemanticBlockStore = std::unordered_map<BlockIndex, SemanticBlock, IndexHash>;

void ToSemanticBlockMsg(const SemanticBlock& block, asu_msgs::SemanticBlock* msg);
// The message's arrays must be consistent (voxels ascending and < 512, labels < num_classes,
// per-voxel arrays of the voxel count, prob/prev_prob of voxels x num_classes) and num_classes
// must be kNumClasses; otherwise an error naming the field and *block is unchanged. entropy_nats
// is recomputed from prob; `updated` is set to 0 (the message does not carry it).
Status FromSemanticBlockMsg(const asu_msgs::SemanticBlock& msg, int num_classes,
                            SemanticBlock* block);

// One update: `changed` lists blocks recomputed or removed (SemanticMap::update's `updated`); those
// present in `blocks` are sent, the others go to removed_blocks. With full_map, `changed` should be
// every block of the store (see AllBlockIndices).
void ToSemanticBlocksMsg(const SemanticBlockStore& blocks, const std::vector<BlockIndex>& changed,
                         bool full_map, double voxel_size_m, std::uint64_t update_count,
                         const std_msgs::Header& header, asu_msgs::SemanticBlocks* msg);

// Every block index of the store, sorted (fusion::BlockIndexLess).
std::vector<BlockIndex> AllBlockIndices(const SemanticBlockStore& blocks);

// The global voxel index of voxel `linear` (x + 8 * (y + 8 * z)) of block `block`.
VoxelIndex GlobalVoxelIndex(const BlockIndex& block, int linear);

// Every surface voxel of the store as a point: fields x, y, z (float32, the voxel centre in the
// map frame), rgb (float32 holding 0x00RRGGBB, the class colour of the catalog, as PCL packs it),
// label (uint32, the argmax class) and confidence (float32, its probability); 24 bytes per point,
// little-endian, unordered (height 1), in block order then voxel order.
void ToSemanticCloudMsg(const SemanticBlockStore& blocks, double voxel_size_m,
                        const std_msgs::Header& header, sensor_msgs::PointCloud2* msg);

// Surface voxels per argmax label.
std::array<std::uint32_t, kNumClasses> VoxelsPerClass(const SemanticBlockStore& blocks);

// The class colour packed into a float as PCL's PointXYZRGB does (bits 0x00RRGGBB).
float PackRgb(const std::array<std::uint8_t, 3>& rgb);

}  // namespace asu::semantic
