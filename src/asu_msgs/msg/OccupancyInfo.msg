# Coarse information cells of the occupancy map (asu_occupancy_node, topic occupancy_info): every cell with a known voxel.
std_msgs/Header header        # frame_id = map
float64 voxel_size_m
uint16 cell_voxels            # cell edge in voxels (4: 0.2 m)
float64 unknown_voxel_gain_nats
int32[] cells                 # x, y, z triples of cell indices (cell c covers voxels [c*n, c*n+n))
uint16[] known
uint16[] occupied
uint16[] frontier
float32[] geometry_info_nats
