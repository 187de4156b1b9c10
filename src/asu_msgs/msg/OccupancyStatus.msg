std_msgs/Header header
uint64 frames_inserted
uint64 frames_dropped
uint64 num_occupied             # leaf voxels at the map resolution
uint64 num_free
uint64 num_frontier
float64 total_entropy_nats      # sum of the binary entropy over known voxels (paper eq. 3-5)
float64 mean_entropy_nats
float64 insert_ms_last
string last_error
