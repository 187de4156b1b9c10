# One object instance found in the semantic map (a connected component of one object class).
uint32 id                       # stable across updates, never reused
uint16 class_id                 # asu_core class catalog id
string class_name
float32 confidence              # mean probability of the class over the object's voxels
uint32 num_voxels
geometry_msgs/Point box_min_m   # axis-aligned box of the voxels' cubes, map frame
geometry_msgs/Point box_max_m
geometry_msgs/Point centroid_m  # mean of the voxel centres, map frame
