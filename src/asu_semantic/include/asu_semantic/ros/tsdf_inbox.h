// The TSDF input of the semantic node: asu_msgs/TsdfBlocks messages (from asu_fusion_node) are
// checked and collected between two map updates, then applied at once to the node's mirror of
// the fusion volume. Collecting keeps the newest version of each block only, so the memory held
// between updates is bounded by the blocks that changed, however many messages arrive while the
// network runs. Not thread-safe (the server guards it with a mutex).
#pragma once

#include <asu_msgs/TsdfBlock.h>
#include <asu_msgs/TsdfBlocks.h>
#include <ros/time.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "asu_core/status.h"
#include "asu_fusion/tsdf_volume.h"
#include "asu_semantic/semantic_map.h"

namespace asu::semantic {

// Block indices beyond this (in blocks, any axis) are refused: their voxel indices would leave
// the range the object tracker packs (+-(2^20 - 2) voxels; 6.5 km at 0.05 m).
constexpr int kMaxAbsBlockIndex = 131070;

// The voxel size, block size and truncation of a message, checked (TsdfConfig::validate and 8^3
// blocks, the network's block size); max_blocks is unbounded (fusion bounds the volume).
Status TsdfGeometryFromMsg(const asu_msgs::TsdfBlocks& msg, fusion::TsdfConfig* geometry);
bool SameGeometry(const fusion::TsdfConfig& a, const fusion::TsdfConfig& b);
// "voxel 0.05 m, 8^3 blocks, truncation 0.15 m"
std::string DescribeGeometry(const fusion::TsdfConfig& geometry);

// A block of block_size^3 voxels: array sizes s^3 (rgb 3 s^3), finite tsdf and weight values, an
// index within kMaxAbsBlockIndex; otherwise an error naming the block and what is wrong, and
// *block is unchanged.
Status TsdfBlockFromMsg(const asu_msgs::TsdfBlock& msg, int block_size_voxels,
                        fusion::TsdfBlock* block);

// What arrived since the last take().
struct TsdfBatch {
  // Replace the mirror (and clear the semantic map) before applying the blocks: set by a
  // full_volume message and by the first message ever.
  bool reset = false;
  fusion::TsdfConfig geometry;  // of the blocks (meaningful when messages > 0)
  std::map<BlockIndex, fusion::TsdfBlock, fusion::BlockIndexLess> blocks;  // newest version each
  std::size_t messages = 0;                                                // accepted messages
  std::uint64_t newest_integration_count = 0;
  ros::Time newest_stamp;        // header stamp of the newest accepted message
  ros::WallTime oldest_arrival;  // arrival of the first accepted message
  bool empty() const { return messages == 0; }
};

struct TsdfInboxCounts {
  std::uint64_t messages = 0;           // received
  std::uint64_t rejected_messages = 0;  // wrong geometry: nothing used
  std::uint64_t rejected_blocks = 0;    // bad blocks skipped (the rest of their message is used)
};

class TsdfInbox {
 public:
  // Checks msg against the geometry of the previous accepted message; a different geometry is
  // allowed only with full_volume (the mirror is then rebuilt). A rejected message stages nothing
  // and returns an error naming the values. Bad blocks are skipped and counted; *block_error
  // (optional) receives the first one's error ("" when none).
  Status add(const asu_msgs::TsdfBlocks& msg, ros::WallTime arrival,
             std::string* block_error = nullptr);
  // The staged batch; the inbox is empty afterwards (the geometry is remembered).
  TsdfBatch take();
  bool empty() const { return batch_.empty(); }
  const TsdfInboxCounts& counts() const { return counts_; }

 private:
  bool has_geometry_ = false;
  fusion::TsdfConfig geometry_;
  TsdfBatch batch_;
  TsdfInboxCounts counts_;
};

// Applies a batch to the mirror and marks the semantic map: on reset the mirror is replaced by an
// empty volume of the batch's geometry and the map cleared, then every block is marked
// (markAll); otherwise the blocks are copied in and markChanged is called. Returns true when the
// mirror was replaced (*geometry_changed: its geometry differs from the old mirror's, or there
// was none). An empty batch changes nothing.
bool ApplyTsdfBatch(TsdfBatch batch, std::unique_ptr<fusion::TsdfVolume>* mirror, SemanticMap* map,
                    bool* geometry_changed = nullptr);

}  // namespace asu::semantic
