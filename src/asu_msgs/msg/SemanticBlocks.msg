# Semantic labels of the TSDF volume, per block (asu_semantic_node, topic semantic/blocks).
# Incremental: the blocks recomputed by one update and the blocks whose labels are gone; a
# message with full_map = true replaces everything the receiver has (a resync).
std_msgs/Header header          # frame_id = map; stamp = stamp of the newest TSDF data used
float64 voxel_size_m
uint16 block_size_voxels        # 8
uint16 num_classes              # entries per voxel in prob / prev_prob
uint64 update_count             # semantic map updates so far
bool full_map                   # true: every block of the map (new subscriber, resync)
int32[] removed_blocks          # x, y, z triples of blocks whose labels are gone
SemanticBlock[] blocks          # recomputed in this update (or every block when full_map)
