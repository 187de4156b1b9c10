# An OctoMap, serialized like octomap_msgs/Octomap (which Debian does not package).
std_msgs/Header header      # frame_id = map
bool binary                 # true: OcTree::writeBinaryData (occupied/free bits), false: full data
string id                   # OcTree type id, "OcTree"
float64 resolution          # voxel size (m)
int8[] data                 # the serialized tree
