# How well the robot has understood the scene so far, judged against the simulator's ground
# truth (asu_sim_referee, topic referee/score, 1 Hz). Voxels on the shared 5 cm grid.
std_msgs/Header header
uint64 gt_voxels                # ground-truth surface voxels with a class (> 0); with the
                                # referee's ~observable_only (default) only those the camera
                                # sees from some reachable pose (not outer wall faces, ...)
uint64 observed_voxels          # of those, with a labelled surface voxel at or next to them
uint64 correct_voxels           # of those, labelled with the ground-truth class
float64 observed_fraction       # observed_voxels / gt_voxels
float64 correct_fraction        # correct_voxels / gt_voxels
float64 voxel_accuracy          # correct_voxels / observed_voxels (segmentation accuracy)
uint64 labelled_voxels          # surface voxels in the semantic map
uint32 objects_total            # ground-truth instances (furniture, >= min voxels)
uint32 objects_identified       # of those, with at least half of their voxels labelled correctly
float64 distance_m              # driven by the robot (ground truth odometry)
float64 time_s                  # simulated time since the referee started
uint32 collisions               # collision events reported by the simulator
