# The TSDF blocks that changed in one integration (or a full dump), for the semantic node.
std_msgs/Header header          # frame_id = map; stamp = the depth frame's stamp
float64 voxel_size_m
uint16 block_size_voxels
float64 truncation_distance_m
uint64 integration_count        # frames integrated so far (a gap means blocks were missed)
bool full_volume                # true: every allocated block (a resync), false: the changed ones
TsdfBlock[] blocks
